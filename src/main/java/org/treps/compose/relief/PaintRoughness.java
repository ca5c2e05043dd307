package org.treps.compose.relief;

import org.treps.model.NormalMap;

/**
 * The paint's roughness per texel for a physically based material (glTF's perceptual roughness r, GGX alpha = r^2):
 * a base roughness widened by how much the normals spread within each texel's 3x3 neighbourhood. Relief finer than
 * a renderer resolves scatters light like microfacets do, so a brushstroke's ridges read rougher than a smooth wash;
 * the spread is Toksvig's: mean unit normal of length L gives a slope variance (1 - L) / L, added to alpha^2.
 */
public final class PaintRoughness {
    /** Oil paint without varnish: a broad sheen, neither chalk nor gloss. */
    public static final double DEFAULT_BASE = 0.6;

    private PaintRoughness() {}

    /** The roughness of every texel of {@code normals} (not modified), rows top first, each in base..1. */
    public static float[] of(NormalMap normals, double base) {
        if (!(base > 0 && base <= 1)) throw new IllegalArgumentException("base roughness must lie in (0, 1], was " + base);
        int w = normals.width(), h = normals.height();
        float[] n = normals.data(), out = new float[w * h];
        double alpha2 = Math.pow(base, 4);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double sx = 0, sy = 0, sz = 0;
                int count = 0;
                for (int yy = Math.max(0, y - 1); yy <= Math.min(h - 1, y + 1); yy++)
                    for (int xx = Math.max(0, x - 1); xx <= Math.min(w - 1, x + 1); xx++) {
                        int i = 3 * (yy * w + xx);
                        sx += n[i];
                        sy += n[i + 1];
                        sz += n[i + 2];
                        count++;
                    }
                double length = Math.min(1, Math.sqrt(sx * sx + sy * sy + sz * sz) / count);
                double variance = length > 1e-6 ? (1 - length) / length : 1;
                out[y * w + x] = (float) Math.min(1, Math.pow(alpha2 + variance, 0.25));
            }
        return out;
    }
}
