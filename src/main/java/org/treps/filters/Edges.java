package org.treps.filters;

/** How a neighbourhood reads past the image border. */
public enum Edges {
    /** Repeat the border pixel. */
    CLAMP,
    /** Read from the opposite side, for tileable maps. */
    WRAP;

    int index(int i, int n) {
        if (i >= 0 && i < n) return i;
        if (this == CLAMP) return i < 0 ? 0 : n - 1;
        int m = i % n;
        return m < 0 ? m + n : m;
    }
}
