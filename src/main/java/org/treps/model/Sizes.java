package org.treps.model;

/** Limits on image sizes, checked before any pixel buffer is allocated. */
public final class Sizes {
    /** Longest side TRePS accepts; 16384 is the largest texture the seed's stress tests asked for, doubled. */
    public static final int MAX_SIDE = 32768;
    /** A float per pixel plus colour must fit a Java array and a sane heap: 2^28 pixels (16384x16384). */
    public static final long MAX_PIXELS = 1L << 28;

    private Sizes() {}

    /** @throws IllegalArgumentException when the size is not positive or too large to allocate */
    public static void check(int width, int height) {
        String problem = problem(width, height);
        if (problem != null) throw new IllegalArgumentException(problem);
    }

    /** The reason {@code width x height} is refused, or null when it is acceptable. */
    public static String problem(long width, long height) {
        if (width <= 0 || height <= 0) return "size " + width + "x" + height + " is not positive";
        if (width > MAX_SIDE || height > MAX_SIDE)
            return "size " + width + "x" + height + " exceeds the largest side TRePS handles (" + MAX_SIDE + ")";
        if (width * height > MAX_PIXELS)
            return "size " + width + "x" + height + " has " + width * height + " pixels, more than the " + MAX_PIXELS + " TRePS can hold";
        return null;
    }

    public static int pixelCount(int width, int height) {
        check(width, height);
        return width * height;
    }
}
