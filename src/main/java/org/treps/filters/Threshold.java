package org.treps.filters;

import java.util.List;

/** v >= level -> 1, else 0: keeps only the thickest paint. */
public record Threshold(double level) implements PlaneFilter {
    public static final FilterType<Threshold> TYPE = new FilterType<>("Threshold", "1 where v >= level, else 0",
            Threshold.class, List.of(Param.ofDouble("level", 0, 1, 0.5, "", "cut-off")),
            true, true, v -> new Threshold((Double) v.get(0)), f -> List.of(f.level));

    public Threshold {
        if (!(level >= 0 && level <= 1)) throw new IllegalArgumentException("level: " + level + " lies outside 0..1");
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float t = (float) level;
        float[] out = new float[src.length];
        for (int i = 0; i < src.length; i++) out[i] = src[i] >= t ? 1f : 0f;
        return out;
    }
}
