package org.treps.filters;

import java.util.List;

/** v * scale + offset, clamped to 0..1: moves and stretches the height range. */
public record ScaleOffset(double scale, double offset) implements PlaneFilter {
    public static final FilterType<ScaleOffset> TYPE = new FilterType<>("ScaleOffset",
            "clamp(v * scale + offset, 0, 1)", ScaleOffset.class,
            List.of(Param.ofDouble("scale", -16, 16, 1, "", "multiplier"),
                    Param.ofDouble("offset", -1, 1, 0, "", "added after scaling")),
            true, true, v -> new ScaleOffset((Double) v.get(0), (Double) v.get(1)), f -> List.of(f.scale, f.offset));

    public ScaleOffset {
        if (!Double.isFinite(scale) || scale < -16 || scale > 16) throw new IllegalArgumentException("scale: " + scale + " lies outside -16..16");
        if (!Double.isFinite(offset) || offset < -1 || offset > 1) throw new IllegalArgumentException("offset: " + offset + " lies outside -1..1");
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        float s = (float) scale, o = (float) offset;
        float[] out = new float[src.length];
        for (int i = 0; i < src.length; i++) out[i] = Planes.clamp01(src[i] * s + o);
        return out;
    }
}
