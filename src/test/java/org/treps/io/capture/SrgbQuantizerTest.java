package org.treps.io.capture;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class SrgbQuantizerTest {
    /** The table's codes are the rounded sRGB curve's, on seeded random values, every code's own value, and the ends. */
    @ParameterizedTest
    @ValueSource(ints = {8, 16})
    void gives_the_rounded_srgb_code_of_every_value(int bits) {
        SrgbQuantizer q = new SrgbQuantizer(bits);
        int max = (1 << bits) - 1;
        Random r = new Random(bits);
        for (int i = 0; i < 200_000; i++) {
            float v = i % 2 == 0 ? r.nextFloat() : r.nextFloat() * 0.01f;
            assertCode(q, v, max);
        }
        for (int c = 0; c <= max; c++) assertCode(q, (float) LinearPhotos.srgbToLinear((double) c / max), max);
        for (float v : new float[] {0, -0.5f, 1, 1.5f, Float.NaN, Float.MIN_VALUE}) assertCode(q, v, max);
    }

    private static void assertCode(SrgbQuantizer q, float v, int max) {
        int want = Float.isNaN(v) ? 0 : (int) Math.round(LinearPhotos.linearToSrgb(v) * max);
        if (q.code(v) != want) assertThat(q.code(v)).as("code of %s", v).isEqualTo(want);
    }
}
