package org.treps.filters;

import java.util.SplittableRandom;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;

/** Seeded inputs for filter tests. */
final class TestFields {
    private TestFields() {}

    static RgbaImage randomColour(int w, int h, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) px[i] = r.nextInt();
        return new RgbaImage(w, h, px);
    }

    static StrokeField randomStroke(int w, int h, long seed) {
        return StrokeField.of(randomColour(w, h, seed), new StrokeInfo(7, 3, 10));
    }

    static HeightMap randomHeight(int w, int h, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        float[] a = new float[w * h];
        for (int i = 0; i < a.length; i++) a[i] = (float) r.nextDouble();
        return new HeightMap(w, h, a);
    }

    static HeightMap constant(int w, int h, float v) {
        float[] a = new float[w * h];
        java.util.Arrays.fill(a, v);
        return new HeightMap(w, h, a);
    }

    /** A field whose working value is {@code values} (gray and colour random). */
    static StrokeField strokeWithValue(int w, int h, float[] values, int index, int total) {
        return StrokeField.of(randomColour(w, h, 99), new StrokeInfo(1, index, total)).withValue(values);
    }
}
