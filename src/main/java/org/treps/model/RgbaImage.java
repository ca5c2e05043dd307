package org.treps.model;

import java.util.Arrays;

/**
 * A plain ARGB pixel buffer (0xAARRGGBB, row-major, no padding) so the lower layers never need AWT.
 * Alpha is straight (not premultiplied); for a stroke it is the paint coverage.
 */
public final class RgbaImage {
    private final int width;
    private final int height;
    private final int[] argb;

    /** Wraps {@code argb} without copying; the caller hands over ownership. */
    public RgbaImage(int width, int height, int[] argb) {
        Sizes.check(width, height);
        if (argb.length != width * height)
            throw new IllegalArgumentException("need " + width * height + " pixels for " + width + "x" + height + ", got " + argb.length);
        this.width = width;
        this.height = height;
        this.argb = argb;
    }

    public RgbaImage(int width, int height) {
        this(width, height, new int[Sizes.pixelCount(width, height)]);
    }

    public int width() { return width; }
    public int height() { return height; }

    public int argb(int x, int y) { return argb[y * width + x]; }

    public void setArgb(int x, int y, int value) { argb[y * width + x] = value; }

    /** The backing array, for bulk loops; writes show through. */
    public int[] pixels() { return argb; }

    public RgbaImage copy() { return new RgbaImage(width, height, argb.clone()); }

    @Override public boolean equals(Object o) {
        return o instanceof RgbaImage other && other.width == width && other.height == height && Arrays.equals(other.argb, argb);
    }

    @Override public int hashCode() { return 31 * (31 * width + height) + Arrays.hashCode(argb); }

    @Override public String toString() { return "RgbaImage[" + width + "x" + height + "]"; }
}
