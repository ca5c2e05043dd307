package org.treps.filters;

import java.util.List;

/** 1 - v: turns raised paint into paint pushed into the canvas (the seed's colour invert). */
public record Invert() implements PlaneFilter {
    public static final FilterType<Invert> TYPE = new FilterType<>("Invert", "1 - v", Invert.class,
            List.of(), true, true, v -> new Invert(), f -> List.of());

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float[] out = new float[src.length];
        for (int i = 0; i < src.length; i++) out[i] = 1f - src[i];
        return out;
    }
}
