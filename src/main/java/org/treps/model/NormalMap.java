package org.treps.model;

import java.util.Arrays;

/**
 * Unit surface normals per pixel, interleaved x,y,z floats, row-major. The canvas lies in the x,y plane
 * with +z towards the viewer, +x right and +y up (the OpenGL convention); a flat canvas is (0,0,1).
 */
public final class NormalMap {
    private final int width;
    private final int height;
    private final float[] xyz;

    /** Wraps {@code xyz} (3 floats a pixel) without copying; the caller hands over ownership. */
    public NormalMap(int width, int height, float[] xyz) {
        Sizes.check(width, height);
        if (xyz.length != 3L * width * height)
            throw new IllegalArgumentException("need " + 3L * width * height + " floats for " + width + "x" + height + ", got " + xyz.length);
        this.width = width;
        this.height = height;
        this.xyz = xyz;
    }

    /** A flat map: every normal (0,0,1). */
    public static NormalMap flat(int width, int height) {
        float[] xyz = new float[3 * Sizes.pixelCount(width, height)];
        for (int i = 2; i < xyz.length; i += 3) xyz[i] = 1f;
        return new NormalMap(width, height, xyz);
    }

    public int width() { return width; }
    public int height() { return height; }

    public float x(int px, int py) { return xyz[3 * (py * width + px)]; }
    public float y(int px, int py) { return xyz[3 * (py * width + px) + 1]; }
    public float z(int px, int py) { return xyz[3 * (py * width + px) + 2]; }

    public void set(int px, int py, float nx, float ny, float nz) {
        int i = 3 * (py * width + px);
        xyz[i] = nx;
        xyz[i + 1] = ny;
        xyz[i + 2] = nz;
    }

    /** The backing array, for bulk loops; writes show through. */
    public float[] data() { return xyz; }

    public NormalMap copy() { return new NormalMap(width, height, xyz.clone()); }

    public boolean sameSize(int w, int h) { return width == w && height == h; }

    @Override public boolean equals(Object o) {
        return o instanceof NormalMap other && other.width == width && other.height == height && Arrays.equals(other.xyz, xyz);
    }

    @Override public int hashCode() { return 31 * (31 * width + height) + Arrays.hashCode(xyz); }

    @Override public String toString() { return "NormalMap[" + width + "x" + height + "]"; }
}
