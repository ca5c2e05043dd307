package org.treps.compose.colour;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The 16-bit unsigned float of the Kubelka-Munk canvas: its range, its precision, order, and unbiased dithering. */
class UnsignedHalfTest {
    @Test void normalNumbersComeBackWithinAQuarterOfAThousandth() {
        SplittableRandom r = new SplittableRandom(16);
        for (int i = 0; i < 100_000; i++) {
            float v = (float) Math.pow(2, r.nextDouble(-17, 13.99));
            float back = UnsignedHalf.decode(UnsignedHalf.encode(v));
            assertThat(Math.abs(back - v) / v).as("%s", v).isLessThanOrEqualTo(0x1p-12f);
        }
    }

    @Test void tinyValuesUnderflowGraduallyInStepsOf2ToTheMinus28() {
        for (float v = 0; v < 0x1p-17f; v += 0x1p-31f)
            assertThat((double) Math.abs(UnsignedHalf.decode(UnsignedHalf.encode(v)) - v)).as("%s", v).isLessThanOrEqualTo(0x1p-29);
    }

    @Test void theRangeCoversEveryPaintAndClampsBeyond() {
        assertThat(UnsignedHalf.MAX).isBetween(16_000f, 16_384f);
        assertThat(UnsignedHalf.decode(UnsignedHalf.encode(1e9f))).isEqualTo(UnsignedHalf.MAX);
        assertThat(UnsignedHalf.decode(UnsignedHalf.encode(Float.POSITIVE_INFINITY))).isEqualTo(UnsignedHalf.MAX);
        for (float v : new float[] {0f, -0f, -1f, Float.NaN}) assertThat(UnsignedHalf.encode(v)).as("%s", v).isZero();
        // the darkest and the lightest 8-bit colours' K/S (black, the primaries, white) fit inside
        for (int rgb : new int[] {0x000000, 0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00, 0x00FFFF, 0xFF00FF, 0xFFFFFF})
            for (float ks : KubelkaMunk.paint(Srgb.linear(rgb >>> 16), Srgb.linear((rgb >>> 8) & 255), Srgb.linear(rgb & 255)).ks())
                assertThat(ks).as("%06X", rgb).isLessThan(UnsignedHalf.MAX / 2);
    }

    @Test void codesAreInTheOrderOfTheirValues() {
        float last = -1;
        for (int c = 0; c <= UnsignedHalf.MAX_CODE; c++) {
            float v = UnsignedHalf.decode((short) c);
            assertThat(v).as("code %d", c).isGreaterThan(last);
            assertThat(UnsignedHalf.encode(v)).as("code %d", c).isEqualTo((short) c);
            last = v;
        }
    }

    @Test void ditheredRoundingIsRightOnAverage() {
        SplittableRandom r = new SplittableRandom(4);
        for (float v : new float[] {1e-7f, 0.0123f, 0.7f, 3.3f, 5000.3f}) {
            short below = UnsignedHalf.encode(v, 0);
            float step = UnsignedHalf.decode((short) (below + 1)) - UnsignedHalf.decode(below);
            double sum = 0;
            int n = 200_000;
            for (int i = 0; i < n; i++) sum += UnsignedHalf.decode(UnsignedHalf.encode(v, r.nextInt(4096)));
            // rounding to nearest is off by up to half a step every time; the dither's mean by 0.1 % of one (18 sigma: 2 %)
            assertThat(Math.abs(sum / n - v)).as("%s", v).isLessThan(0.02 * step);
        }
    }
}
