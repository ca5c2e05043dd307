package org.treps.render;

import org.treps.model.NormalMap;

/**
 * A normal map as the GPU sees it: each component c in -1..1 stored as the byte round((c+1)/2*255),
 * RGB, rows top first. The same bytes feed the CPU reference, so comparisons test the shading, not
 * the encoding.
 */
public final class NormalTexture {
    private NormalTexture() {}

    /** Encodes {@code normals} (not modified) with their x,y scaled by {@code bump} and renormalised. */
    public static byte[] encode(NormalMap normals, double bump) {
        float[] n = normals.data();
        byte[] rgb = new byte[n.length];
        for (int i = 0; i < n.length; i += 3) {
            int p = packed(n, i, bump);
            rgb[i] = (byte) (p >> 16);
            rgb[i + 1] = (byte) (p >> 8);
            rgb[i + 2] = (byte) p;
        }
        return rgb;
    }

    /** The normal at {@code n[i..i+2]} encoded as {@link #encode} does, as one 0xRRGGBB value. */
    public static int packed(float[] n, int i, double bump) {
        double x = n[i] * bump, y = n[i + 1] * bump, z = n[i + 2];
        double len = Math.sqrt(x * x + y * y + z * z);
        if (len == 0) { x = 0; y = 0; z = 1; len = 1; }
        return (toByte(x / len) & 0xff) << 16 | (toByte(y / len) & 0xff) << 8 | toByte(z / len) & 0xff;
    }

    public static byte toByte(double c) {
        return (byte) Math.round((Math.max(-1, Math.min(1, c)) + 1) * 0.5 * 255);
    }

    /** The -1..1 component a stored byte stands for, as the shaders decode it (tex * 2 - 1). */
    public static double fromByte(byte b) { return (b & 0xff) / 255.0 * 2 - 1; }
}
