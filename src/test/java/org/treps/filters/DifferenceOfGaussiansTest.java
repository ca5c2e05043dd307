package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

class DifferenceOfGaussiansTest extends FilterContract {
    @Override List<Filter> filters() {
        return List.of(new DifferenceOfGaussians(), new DifferenceOfGaussians(0.5, 3));
    }

    @Test
    void equals_the_difference_of_two_naive_gaussian_blurs_normalised() {
        HeightMap in = TestFields.randomHeight(19, 14, 77);
        double small = 0.8, large = 2.1;
        double[] a = naiveGaussian(in, small), b = naiveGaussian(in, large);
        double max = 0;
        for (int i = 0; i < a.length; i++) max = Math.max(max, a[i] - b[i]);
        HeightMap out = new DifferenceOfGaussians(small, large).apply(in);
        for (int i = 0; i < a.length; i++)
            assertThat((double) out.data()[i]).isCloseTo(Math.max(0, a[i] - b[i]) / max, within(1e-4));
    }

    @Test
    void constant_gives_zero() {
        for (float v : new DifferenceOfGaussians().apply(TestFields.constant(8, 8, 0.7f)).data()) assertThat(v).isZero();
    }

    @Test
    void sigmas_must_be_ordered() {
        assertThatThrownBy(() -> new DifferenceOfGaussians(2, 1)).hasMessageContaining("sigmaSmall < sigmaLarge");
    }

    /** Direct 2-D convolution with unnormalised-then-normalised Gaussian weights, radius ceil(3 sigma), edges clamped. */
    private static double[] naiveGaussian(HeightMap in, double sigma) {
        int r = (int) Math.ceil(3 * sigma), w = in.width(), h = in.height();
        double[] out = new double[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double s = 0, norm = 0;
                for (int j = -r; j <= r; j++)
                    for (int i = -r; i <= r; i++) {
                        double g = Math.exp(-(i * i + j * j) / (2 * sigma * sigma));
                        s += g * in.get(BlurTest.clamp(x + i, w), BlurTest.clamp(y + j, h));
                        norm += g;
                    }
                out[y * w + x] = s / norm;
            }
        return out;
    }
}
