package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.filters.EdgeDetector.Normalisation;
import org.treps.filters.EdgeDetector.Operator;
import org.treps.model.HeightMap;

class EdgeDetectorTest extends FilterContract {
    @Override List<Filter> filters() {
        List<Filter> out = new ArrayList<>();
        for (Operator o : Operator.values()) for (Normalisation n : Normalisation.values()) out.add(new EdgeDetector(o, n));
        return out;
    }

    @Test
    void constant_image_has_no_edges() {
        for (Filter f : filters()) {
            HeightMap out = ((EdgeDetector) f).apply(TestFields.constant(9, 7, 0.6f));
            for (float v : out.data()) assertThat(v).as(f.toString()).isZero();
        }
    }

    @Test
    void sobel_on_a_step_edge_matches_the_hand_computed_kernel_sum() {
        // columns 0..3 are 0, columns 4..7 are 1: next to the step Gx = (1 + 2 + 1) * 1 = 4, Gy = 0
        HeightMap step = new HeightMap(8, 5);
        for (int y = 0; y < 5; y++) for (int x = 4; x < 8; x++) step.set(x, y, 1f);
        HeightMap byKernel = new EdgeDetector(Operator.SOBEL, Normalisation.KERNEL).apply(step);
        HeightMap byMax = new EdgeDetector(Operator.SOBEL, Normalisation.MAXIMUM).apply(step);
        float expected = (float) (4 / (4 * Math.sqrt(2)));
        for (int y = 0; y < 5; y++)
            for (int x = 0; x < 8; x++) {
                boolean atStep = x == 3 || x == 4;
                assertThat(byKernel.get(x, y)).isCloseTo(atStep ? expected : 0f, within(1e-6f));
                assertThat(byMax.get(x, y)).isCloseTo(atStep ? 1f : 0f, within(1e-6f));
            }
    }

    @Test
    void magnitude_equals_explicit_kernel_convolution() {
        HeightMap in = TestFields.randomHeight(15, 11, 8);
        float[][][] kernels = {
                {{-1, 0, 1}, {-1, 0, 1}, {-1, 0, 1}},
                {{-1, 0, 1}, {-2, 0, 2}, {-1, 0, 1}},
                {{-3 / 3f, 0, 3 / 3f}, {-10 / 3f, 0, 10 / 3f}, {-3 / 3f, 0, 3 / 3f}}};
        Operator[] ops = {Operator.PREWITT, Operator.SOBEL, Operator.SCHARR};
        for (int k = 0; k < ops.length; k++) {
            float[] m = new EdgeDetector(ops[k], Normalisation.KERNEL).magnitude(in.data(), 15, 11);
            for (int y = 0; y < 11; y++)
                for (int x = 0; x < 15; x++) {
                    double gx = 0, gy = 0;
                    for (int j = -1; j <= 1; j++)
                        for (int i = -1; i <= 1; i++) {
                            double p = in.get(BlurTest.clamp(x + i, 15), BlurTest.clamp(y + j, 11));
                            gx += kernels[k][j + 1][i + 1] * p;
                            gy += kernels[k][i + 1][j + 1] * p; // the transpose: rows below minus rows above
                        }
                    assertThat((double) m[y * 15 + x]).as(ops[k] + " at " + x + "," + y).isCloseTo(Math.hypot(gx, gy), within(1e-5));
                }
        }
        float[] r = new EdgeDetector(Operator.ROBERTS, Normalisation.KERNEL).magnitude(in.data(), 15, 11);
        for (int y = 0; y < 11; y++)
            for (int x = 0; x < 15; x++) {
                double gx = in.get(x, y) - in.get(BlurTest.clamp(x + 1, 15), BlurTest.clamp(y + 1, 11));
                double gy = in.get(BlurTest.clamp(x + 1, 15), y) - in.get(x, BlurTest.clamp(y + 1, 11));
                assertThat((double) r[y * 15 + x]).isCloseTo(Math.hypot(gx, gy), within(1e-6));
            }
    }
}
