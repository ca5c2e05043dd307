package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

class BlurTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new Blur(), new Blur(3, Blur.Weighting.BOX), new Blur(5, Blur.Weighting.GAUSSIAN));
    }

    @Test
    void constant_stays_constant() {
        for (Filter f : filters()) {
            HeightMap out = ((Blur) f).apply(TestFields.constant(13, 9, 0.375f));
            for (float v : out.data()) assertThat(v).isCloseTo(0.375f, within(1e-6f));
        }
    }

    @Test
    void box_level_1_spreads_an_impulse_over_nine_pixels() {
        HeightMap in = new HeightMap(5, 5);
        in.set(2, 2, 1f);
        HeightMap out = new Blur(1, Blur.Weighting.BOX).apply(in);
        for (int y = 0; y < 5; y++)
            for (int x = 0; x < 5; x++)
                assertThat(out.get(x, y)).isCloseTo(Math.abs(x - 2) <= 1 && Math.abs(y - 2) <= 1 ? 1 / 9f : 0f, within(1e-7f));
    }

    @Test
    void separable_equals_naive_two_dimensional_convolution() {
        HeightMap in = TestFields.randomHeight(23, 17, 42);
        for (Filter f : filters()) {
            Blur b = (Blur) f;
            float[] k = b.kernel();
            int r = k.length / 2;
            HeightMap out = b.apply(in);
            for (int y = 0; y < in.height(); y++)
                for (int x = 0; x < in.width(); x++) {
                    double s = 0;
                    for (int j = -r; j <= r; j++)
                        for (int i = -r; i <= r; i++)
                            s += k[i + r] * k[j + r] * in.get(clamp(x + i, in.width()), clamp(y + j, in.height()));
                    assertThat((double) out.get(x, y)).as(b + " at " + x + "," + y).isCloseTo(s, within(1e-5));
                }
        }
    }

    @Test
    void kernel_has_the_neighbourhood_of_equation_4_1_and_sums_to_one() {
        for (int n = 1; n <= 6; n++) {
            for (Blur.Weighting w : Blur.Weighting.values()) {
                float[] k = new Blur(n, w).kernel();
                assertThat((k.length * k.length) - 1).isEqualTo((2 * n + 1) * (2 * n + 1) - 1);
                double sum = 0;
                for (float v : k) sum += v;
                assertThat(sum).isCloseTo(1.0, within(1e-6));
            }
        }
    }

    @Test
    void flat_normals_stay_flat() {
        NormalMap out = new Blur(2, Blur.Weighting.BOX).apply(NormalMap.flat(6, 5));
        for (int i = 0; i < 30; i++) {
            assertThat(out.data()[3 * i]).isZero();
            assertThat(out.data()[3 * i + 2]).isCloseTo(1f, within(1e-6f));
        }
    }

    @Test
    void out_of_range_level_is_refused_with_the_range() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> new Blur(0, Blur.Weighting.BOX)).hasMessageContaining("1..32");
    }

    static int clamp(int i, int n) {
        return Math.max(0, Math.min(n - 1, i));
    }
}
