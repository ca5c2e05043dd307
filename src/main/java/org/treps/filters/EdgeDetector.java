package org.treps.filters;

import java.util.List;

/**
 * Gradient magnitude sqrt(Gx^2 + Gy^2) of a classical 3x3 (Roberts: 2x2) operator, normalised either
 * by the field's largest magnitude or by the operator's largest possible one (sqrt 2 times the sum
 * of its positive weights), so the result lies in 0..1. Edges clamp.
 */
public record EdgeDetector(Operator operator, Normalisation normalisation) implements PlaneFilter {
    public enum Operator {
        ROBERTS(0, 1), PREWITT(1, 3), SOBEL(2, 4), SCHARR(10f / 3f, 16f / 3f);

        /** Centre weight of the smoothing column [1 c 1] (scaled so Scharr is 3,10,3 / 3). */
        final float centre;
        /** Sum of the positive weights of Gx. */
        final float positiveSum;

        Operator(float centre, float positiveSum) {
            this.centre = centre;
            this.positiveSum = positiveSum;
        }
    }

    public enum Normalisation {
        /** Divide by the largest magnitude in this field. */
        MAXIMUM,
        /** Divide by the largest magnitude the operator can give on 0..1 input. */
        KERNEL
    }

    public static final FilterType<EdgeDetector> TYPE = new FilterType<>("EdgeDetector",
            "gradient magnitude of Roberts, Prewitt, Sobel or Scharr, normalised", EdgeDetector.class,
            List.of(Param.ofEnum("operator", Operator.class, Operator.SOBEL, "edge operator"),
                    Param.ofEnum("normalisation", Normalisation.class, Normalisation.MAXIMUM,
                            "by the field's largest magnitude, or by the operator's largest possible one")),
            true, true, v -> new EdgeDetector((Operator) v.get(0), (Normalisation) v.get(1)),
            f -> List.of(f.operator, f.normalisation));

    public EdgeDetector {
        java.util.Objects.requireNonNull(operator, "operator");
        java.util.Objects.requireNonNull(normalisation, "normalisation");
    }

    public EdgeDetector() {
        this(Operator.SOBEL, Normalisation.MAXIMUM);
    }

    @Override public FilterType<?> type() { return TYPE; }

    /** Raw magnitude before normalisation (Scharr in units of its kernel divided by 3). */
    public float[] magnitude(float[] src, int w, int h) {
        float[] gx = new float[src.length], gy = new float[src.length];
        if (operator == Operator.ROBERTS) Planes.roberts(src, w, h, Edges.CLAMP, gx, gy);
        else Planes.gradient3(src, w, h, operator.centre, Edges.CLAMP, gx, gy);
        float[] m = gx;
        for (int i = 0; i < m.length; i++) m[i] = (float) Math.sqrt(gx[i] * gx[i] + gy[i] * gy[i]);
        return m;
    }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float[] m = magnitude(src, w, h);
        if (normalisation == Normalisation.MAXIMUM) return Planes.normaliseByMax(m);
        float inv = (float) (1 / (Math.sqrt(2) * operator.positiveSum));
        for (int i = 0; i < m.length; i++) m[i] = Math.min(1f, m[i] * inv);
        return m;
    }
}
