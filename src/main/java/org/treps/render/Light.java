package org.treps.render;

/**
 * A point light in canvas units: x and y run 0..1 across the canvas with the origin at the top-left
 * and y pointing down (like image coordinates); z is the height above the canvas in canvas widths.
 * The colour is linear RGB, each channel 0..1 (values above 1 brighten).
 */
public record Light(double x, double y, double z, double red, double green, double blue) {
    public Light {
        if (!(Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z)))
            throw new IllegalArgumentException("light position must be finite, was " + x + "," + y + "," + z);
        if (!(red >= 0 && green >= 0 && blue >= 0))
            throw new IllegalArgumentException("light colour must not be negative, was " + red + "," + green + "," + blue);
    }

    /** A white light at {@code x,y,z}. */
    public static Light white(double x, double y, double z) { return new Light(x, y, z, 1, 1, 1); }

    /** The seed's favourite gallery light in user testing: a warm orange. */
    public static Light warm(double x, double y, double z) { return new Light(x, y, z, 1.0, 0.72, 0.42); }

    public Light at(double nx, double ny, double nz) { return new Light(nx, ny, nz, red, green, blue); }

    public Light withColour(double r, double g, double b) { return new Light(x, y, z, r, g, b); }

    /** The colour as 0xRRGGBB, channels clamped to 0..1. */
    public int rgb() {
        return channel(red) << 16 | channel(green) << 8 | channel(blue);
    }

    private static int channel(double c) { return (int) Math.round(Math.min(1, c) * 255); }
}
