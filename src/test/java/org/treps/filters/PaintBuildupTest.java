package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.filters.PaintBuildup.Function;

class PaintBuildupTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new PaintBuildup(), new PaintBuildup(0.2, 0.9, Function.CUBIC, 0, 0.8, true),
                new PaintBuildup(1, 0, Function.LOGARITHMIC, 0.5, 0.5, false));
    }

    @Test
    void buildup_functions_match_their_formulas() {
        double[] ps = {0, 0.1, 0.25, 0.5, 0.9, 1};
        for (double p : ps) {
            assertThat(Function.LINEAR.at(p)).isCloseTo(p, within(1e-12));
            assertThat(Function.QUADRATIC.at(p)).isCloseTo(p * p, within(1e-12));
            assertThat(Function.CUBIC.at(p)).isCloseTo(p * p * p, within(1e-12));
            assertThat(Function.LOGARITHMIC.at(p)).isCloseTo(Math.log10(1 + 9 * p), within(1e-12));
            assertThat(Function.EXPONENTIAL.at(p)).isCloseTo((Math.pow(10, p) - 1) / 9, within(1e-12));
        }
        for (Function f : Function.values()) {
            assertThat(f.at(0)).isCloseTo(0, within(1e-12));
            assertThat(f.at(1)).isCloseTo(1, within(1e-12));
        }
    }

    @Test
    void height_is_cap_times_weighted_mix_of_gray_and_edges() {
        int w = 4, h = 3, total = 11, index = 6;
        float[] edges = new float[w * h];
        for (int i = 0; i < edges.length; i++) edges[i] = i / 12f;
        StrokeField in = TestFields.strokeWithValue(w, h, edges, index, total);
        PaintBuildup pb = new PaintBuildup(0.3, 0.6, Function.QUADRATIC, 0.1, 0.9, false);
        double p = index / 10.0, cap = 0.1 + 0.8 * p * p;
        float[] out = pb.apply(in).value();
        for (int i = 0; i < out.length; i++) {
            double mix = (0.3 * in.gray()[i] + 0.6 * edges[i]) / 0.9;
            assertThat((double) out[i]).isCloseTo(cap * Math.min(1, mix), within(1e-6));
        }
    }

    @Test
    void later_strokes_sit_higher_and_invert_reverses_that() {
        float[] ones = new float[] {1f};
        PaintBuildup up = new PaintBuildup(0, 1, Function.LINEAR, 0.2, 1, false);
        PaintBuildup down = new PaintBuildup(0, 1, Function.LINEAR, 0.2, 1, true);
        float prevUp = -1, prevDown = 2;
        for (int i = 0; i < 5; i++) {
            float u = up.apply(TestFields.strokeWithValue(1, 1, ones, i, 5)).value()[0];
            float d = down.apply(TestFields.strokeWithValue(1, 1, ones, i, 5)).value()[0];
            assertThat(u).isGreaterThan(prevUp);
            assertThat(d).isLessThan(prevDown);
            prevUp = u;
            prevDown = d;
        }
        assertThat(prevUp).isCloseTo(1f, within(1e-6f));
        assertThat(prevDown).isCloseTo(0.2f, within(1e-6f));
    }

    @Test
    void bad_caps_and_weights_are_refused() {
        assertThatThrownBy(() -> new PaintBuildup(0.5, 0.5, Function.LINEAR, 0.8, 0.2, false)).hasMessageContaining("minHeight <= maxHeight");
        assertThatThrownBy(() -> new PaintBuildup(0, 0, Function.LINEAR, 0, 1, false)).hasMessageContaining("not both be 0");
    }
}
