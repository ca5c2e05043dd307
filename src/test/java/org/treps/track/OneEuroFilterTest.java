package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.util.Random;
import org.junit.jupiter.api.Test;

class OneEuroFilterTest {
    private static final double DT = 1 / 30.0;

    @Test
    void constantInputGivesConstantOutput() {
        OneEuroFilter f = new OneEuroFilter(1.0, 0.01);
        for (int i = 0; i < 100; i++) {
            PixelPoint p = f.filter(new PixelPoint(12.5, -3), i * DT);
            assertThat(p.x()).isEqualTo(12.5);
            assertThat(p.y()).isEqualTo(-3.0);
        }
    }

    @Test
    void atRestItIsAFirstOrderLowPassAtMinCutoff() {
        // beta 0: the filter is an exponential smoother with alpha = 1 / (1 + tau / dt), tau = 1 / (2 pi fc)
        double fc = 2.0;
        OneEuroFilter f = new OneEuroFilter(fc, 0);
        f.filter(new PixelPoint(0, 0), 0);
        double alpha = 1 / (1 + 1 / (2 * Math.PI * fc) / DT);
        double expected = 0;
        for (int i = 1; i <= 20; i++) {
            expected += alpha * (10 - expected);
            assertThat(f.filter(new PixelPoint(10, 0), i * DT).x()).isCloseTo(expected, offset(1e-9));
        }
    }

    @Test
    void stillNoiseIsCutByMoreThanThreeTimes() {
        Random rnd = new Random(7);
        OneEuroFilter f = new OneEuroFilter(0.6, 0.02);
        double rawSq = 0, outSq = 0;
        int n = 300;
        for (int i = 0; i < n; i++) {
            double nx = rnd.nextGaussian() * 2, ny = rnd.nextGaussian() * 2;
            PixelPoint out = f.filter(new PixelPoint(100 + nx, 50 + ny), i * DT);
            if (i < 30) continue;
            rawSq += nx * nx + ny * ny;
            outSq += Math.pow(out.x() - 100, 2) + Math.pow(out.y() - 50, 2);
        }
        assertThat(Math.sqrt(outSq)).isLessThan(Math.sqrt(rawSq) / 3);
    }

    @Test
    void higherBetaLagsLessOnAMovingHead() {
        double lagSlow = lagOnRamp(0.0), lagQuick = lagOnRamp(0.05);
        assertThat(lagQuick).isLessThan(lagSlow / 2);
    }

    @Test
    void resetRestartsAtThePoint() {
        OneEuroFilter f = new OneEuroFilter(1, 0.01);
        f.filter(new PixelPoint(0, 0), 0);
        f.filter(new PixelPoint(5, 5), DT);
        f.reset(new PixelPoint(100, 100), 2 * DT);
        assertThat(f.filter(new PixelPoint(100, 100), 3 * DT)).isEqualTo(new PixelPoint(100, 100));
    }

    @Test
    void rejectsNonsenseParameters() {
        assertThatThrownBy(() -> new OneEuroFilter(0, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new OneEuroFilter(1, -1)).isInstanceOf(IllegalArgumentException.class);
    }

    /** Distance behind a head moving at 200 px/s, after a second. */
    private static double lagOnRamp(double beta) {
        OneEuroFilter f = new OneEuroFilter(0.6, beta);
        PixelPoint out = null;
        for (int i = 0; i <= 30; i++) out = f.filter(new PixelPoint(200 * i * DT, 0), i * DT);
        return 200 - out.x();
    }
}
