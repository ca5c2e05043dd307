package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

/** Invert, ScaleOffset, Threshold and Clamp: one value in, one value out. */
class PointFiltersTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new Invert(), new ScaleOffset(1, 0), new ScaleOffset(2.5, -0.3), new Threshold(0.5), new Threshold(0),
                new Clamp(0, 1), new Clamp(0.2, 0.7));
    }

    @Test
    void formulas_hold_pixel_by_pixel() {
        HeightMap in = TestFields.randomHeight(9, 7, 4);
        float[] inv = new Invert().apply(in).data(), so = new ScaleOffset(2.5, -0.3).apply(in).data();
        float[] th = new Threshold(0.4).apply(in).data(), cl = new Clamp(0.2, 0.7).apply(in).data();
        for (int i = 0; i < in.data().length; i++) {
            float v = in.data()[i];
            assertThat(inv[i]).isEqualTo(1 - v);
            assertThat(so[i]).isCloseTo(Math.max(0, Math.min(1, v * 2.5f - 0.3f)), within(1e-6f));
            assertThat(th[i]).isEqualTo(v >= 0.4f ? 1f : 0f);
            assertThat(cl[i]).isEqualTo(Math.max(0.2f, Math.min(0.7f, v)));
        }
    }

    @Test
    void invert_twice_is_identity_within_rounding() {
        HeightMap in = TestFields.randomHeight(5, 5, 9);
        HeightMap twice = new Invert().apply(new Invert().apply(in));
        for (int i = 0; i < 25; i++) assertThat(twice.data()[i]).isCloseTo(in.data()[i], within(1e-7f));
    }
}
