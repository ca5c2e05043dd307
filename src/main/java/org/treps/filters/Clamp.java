package org.treps.filters;

import java.util.List;

/** min(max(v, low), high): flattens peaks and fills valleys. */
public record Clamp(double low, double high) implements PlaneFilter {
    public static final FilterType<Clamp> TYPE = new FilterType<>("Clamp", "min(max(v, low), high)", Clamp.class,
            List.of(Param.ofDouble("low", 0, 1, 0, "", "lowest value kept"),
                    Param.ofDouble("high", 0, 1, 1, "", "highest value kept")),
            true, true, v -> new Clamp((Double) v.get(0), (Double) v.get(1)), f -> List.of(f.low, f.high));

    public Clamp {
        if (!(low >= 0 && high <= 1 && low <= high))
            throw new IllegalArgumentException("need 0 <= low <= high <= 1, was " + low + ", " + high);
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float lo = (float) low, hi = (float) high;
        float[] out = new float[src.length];
        for (int i = 0; i < src.length; i++) out[i] = Math.min(Math.max(src[i], lo), hi);
        return out;
    }
}
