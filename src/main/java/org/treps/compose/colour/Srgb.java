package org.treps.compose.colour;

/** The sRGB transfer curve (IEC 61966-2-1): 8-bit levels to linear light and back. */
public final class Srgb {
    private static final double[] LINEAR = new double[256];

    static {
        for (int i = 0; i < 256; i++) LINEAR[i] = decode(i / 255.0);
    }

    private Srgb() {}

    /** Linear light 0..1 of an 8-bit sRGB level. */
    public static double linear(int level) { return LINEAR[level]; }

    /** The nearest 8-bit level of linear light {@code v} (clamped to 0..1). */
    public static int level(double v) {
        double c = v <= 0 ? 0 : v >= 1 ? 1 : encode(v);
        return (int) Math.round(c * 255);
    }

    static double decode(double c) {
        return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
    }

    /** The sRGB value 0..1 of linear light {@code v} in 0..1, unrounded. */
    public static double encode(double v) {
        return v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
    }
}
