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
            double x = n[i] * bump, y = n[i + 1] * bump, z = n[i + 2];
            double len = Math.sqrt(x * x + y * y + z * z);
            if (len == 0) { x = 0; y = 0; z = 1; len = 1; }
            rgb[i] = toByte(x / len);
            rgb[i + 1] = toByte(y / len);
            rgb[i + 2] = toByte(z / len);
        }
        return rgb;
    }

    public static byte toByte(double c) {
        return (byte) Math.round((Math.max(-1, Math.min(1, c)) + 1) * 0.5 * 255);
    }

    /** The -1..1 component a stored byte stands for, as the shaders decode it (tex * 2 - 1). */
    public static double fromByte(byte b) { return (b & 0xff) / 255.0 * 2 - 1; }
}
