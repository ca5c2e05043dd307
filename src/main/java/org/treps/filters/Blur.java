package org.treps.filters;

import java.util.List;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * Smooths over the neighbourhood of level n: the (2n+1)^2 - 1 pixels around each pixel (the seed's
 * equation 4.1), weighted equally (box) or by a Gaussian of sigma (2n+1)/6. Separable; edges clamp.
 * After a NormalMap filter it blurs the normals and renormalises them.
 */
public record Blur(int level, Weighting weighting) implements StrokeFilter, NormalsFilter {
    public enum Weighting { BOX, GAUSSIAN }

    public static final int MAX_LEVEL = 32;

    public static final FilterType<Blur> TYPE = new FilterType<>("Blur",
            "average over the (2n+1)^2-1 neighbours, box or Gaussian weights", Blur.class,
            List.of(Param.ofInt("level", 1, MAX_LEVEL, 1, "px", "neighbourhood level n: radius in pixels"),
                    Param.ofEnum("weighting", Weighting.class, Weighting.GAUSSIAN, "equal weights (box) or Gaussian")),
            true, true, v -> new Blur((Integer) v.get(0), (Weighting) v.get(1)), f -> List.of(f.level, f.weighting));

    public Blur {
        if (level < 1 || level > MAX_LEVEL) throw new IllegalArgumentException("level: " + level + " lies outside 1.." + MAX_LEVEL);
        java.util.Objects.requireNonNull(weighting, "weighting");
    }

    public Blur() {
        this(1, Weighting.GAUSSIAN);
    }

    @Override public FilterType<?> type() { return TYPE; }

    /** The 1-D kernel applied along rows and then columns. */
    public float[] kernel() {
        return weighting == Weighting.BOX ? Planes.box(level) : gaussianOfLevel(level);
    }

    static float[] gaussianOfLevel(int level) {
        float[] g = Planes.gaussian((2 * level + 1) / 6.0);
        // keep the seed's neighbourhood: truncate to radius n and renormalise
        int r = g.length / 2;
        if (r <= level) return g;
        float[] k = new float[2 * level + 1];
        double sum = 0;
        for (int i = 0; i < k.length; i++) sum += g[r - level + i];
        for (int i = 0; i < k.length; i++) k[i] = (float) (g[r - level + i] / sum);
        return k;
    }

    float[] blur(float[] plane, int w, int h) {
        return Planes.separable(plane, w, h, kernel(), Edges.CLAMP);
    }

    @Override public StrokeField apply(StrokeField src) {
        return src.withValue(blur(src.value(), src.width(), src.height()));
    }

    @Override public HeightMap apply(HeightMap src) {
        return new HeightMap(src.width(), src.height(), blur(src.data(), src.width(), src.height()));
    }

    @Override public NormalMap apply(NormalMap src) {
        int w = src.width(), h = src.height(), n = w * h;
        float[] xyz = src.data();
        float[][] c = new float[3][n];
        for (int i = 0; i < n; i++) {
            c[0][i] = xyz[3 * i];
            c[1][i] = xyz[3 * i + 1];
            c[2][i] = xyz[3 * i + 2];
        }
        for (int k = 0; k < 3; k++) c[k] = blur(c[k], w, h);
        float[] out = new float[3 * n];
        for (int i = 0; i < n; i++) {
            float x = c[0][i], y = c[1][i], z = c[2][i];
            float len = (float) Math.sqrt(x * x + y * y + z * z);
            if (len == 0) {
                out[3 * i + 2] = 1f;
            } else {
                out[3 * i] = x / len;
                out[3 * i + 1] = y / len;
                out[3 * i + 2] = z / len;
            }
        }
        return new NormalMap(w, h, out);
    }
}
