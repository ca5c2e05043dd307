package org.treps.render;

/**
 * The seed's light map: one colour for the whole canvas whose R,G,B encode the light vector the way a
 * normal map encodes normals (component c stored as (c+1)/2). The texture combiner's DOT3 then gives
 * 4 * sum((a-0.5)(b-0.5)) = n.l per pixel. Unlike the seed, which fed window coordinates straight into R,G,
 * the vector here is the unit direction from the canvas centre to the first light, so DOT3 is a true cosine.
 */
public final class GouraudLightMap {
    private GouraudLightMap() {}

    /** The light map colour as 0xRRGGBB for the first light of {@code lighting} over a canvas with {@code space}. */
    public static int colour(Lighting lighting, CanvasSpace space) {
        double[] l = space.light(lighting.light());
        double[] c = lighting.light().directional() ? new double[3] : space.centre();
        double x = l[0] - c[0], y = l[1] - c[1], z = l[2] - c[2];
        double len = Math.sqrt(x * x + y * y + z * z);
        if (len == 0) { x = 0; y = 0; z = 1; len = 1; }
        return (NormalTexture.toByte(x / len) & 0xff) << 16 | (NormalTexture.toByte(y / len) & 0xff) << 8
                | NormalTexture.toByte(z / len) & 0xff;
    }
}
