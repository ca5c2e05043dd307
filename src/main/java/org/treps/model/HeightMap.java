package org.treps.model;

import java.util.Arrays;

/**
 * Paint height per pixel, 0 (bare canvas) to 1 (thickest paint), row-major floats.
 * A plain container: filters read one and return a new one.
 */
public final class HeightMap {
    private final int width;
    private final int height;
    private final float[] heights;

    /** Wraps {@code heights} without copying; the caller hands over ownership. */
    public HeightMap(int width, int height, float[] heights) {
        Sizes.check(width, height);
        if (heights.length != width * height)
            throw new IllegalArgumentException("need " + width * height + " heights for " + width + "x" + height + ", got " + heights.length);
        this.width = width;
        this.height = height;
        this.heights = heights;
    }

    /** A flat map: every height 0. */
    public HeightMap(int width, int height) {
        this(width, height, new float[Sizes.pixelCount(width, height)]);
    }

    public int width() { return width; }
    public int height() { return height; }

    public float get(int x, int y) { return heights[y * width + x]; }

    public void set(int x, int y, float h) { heights[y * width + x] = h; }

    /** The backing array, for bulk loops; writes show through. */
    public float[] data() { return heights; }

    public HeightMap copy() { return new HeightMap(width, height, heights.clone()); }

    public boolean sameSize(int w, int h) { return width == w && height == h; }

    @Override public boolean equals(Object o) {
        return o instanceof HeightMap other && other.width == width && other.height == height && Arrays.equals(other.heights, heights);
    }

    @Override public int hashCode() { return 31 * (31 * width + height) + Arrays.hashCode(heights); }

    @Override public String toString() { return "HeightMap[" + width + "x" + height + "]"; }
}
