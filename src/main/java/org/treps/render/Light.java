package org.treps.render;

/**
 * A light: a point or a direction. A <b>point light</b> is in canvas units: x and y run 0..1 across the
 * canvas with the origin at the top-left and y pointing down (like image coordinates); z is the height
 * above the canvas in canvas widths. A <b>directional light</b> (RTI's light at infinity) holds the unit
 * vector towards the light instead, x to the canvas right, y to the canvas TOP, z out of the canvas (the
 * normal map's axes), and is not attenuated. The colour is linear RGB, each channel 0..1 (values above 1
 * brighten).
 */
public record Light(double x, double y, double z, double red, double green, double blue, boolean directional) {
    public Light {
        if (!(Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z)))
            throw new IllegalArgumentException("light position must be finite, was " + x + "," + y + "," + z);
        if (!(red >= 0 && green >= 0 && blue >= 0))
            throw new IllegalArgumentException("light colour must not be negative, was " + red + "," + green + "," + blue);
        if (directional) {
            double len = Math.sqrt(x * x + y * y + z * z);
            if (!(len > 1e-12)) throw new IllegalArgumentException("a light direction must not be 0,0,0");
            x /= len;
            y /= len;
            z /= len;
        }
    }

    /** A point light. */
    public Light(double x, double y, double z, double red, double green, double blue) { this(x, y, z, red, green, blue, false); }

    /** A white light at {@code x,y,z}. */
    public static Light white(double x, double y, double z) { return new Light(x, y, z, 1, 1, 1); }

    /** A white directional light towards {@code x,y,z} (x right, y up the canvas, z out; normalised here). */
    public static Light towards(double x, double y, double z) { return new Light(x, y, z, 1, 1, 1, true); }

    /** The seed's favourite gallery light in user testing: a warm orange. */
    public static Light warm(double x, double y, double z) { return new Light(x, y, z, 1.0, 0.72, 0.42); }

    /** The same kind of light (point or directional) with a new position or direction. */
    public Light at(double nx, double ny, double nz) { return new Light(nx, ny, nz, red, green, blue, directional); }

    public Light withColour(double r, double g, double b) { return new Light(x, y, z, r, g, b, directional); }

    /** The colour as 0xRRGGBB, channels clamped to 0..1. */
    public int rgb() {
        return channel(red) << 16 | channel(green) << 8 | channel(blue);
    }

    private static int channel(double c) { return (int) Math.round(Math.min(1, c) * 255); }
}
