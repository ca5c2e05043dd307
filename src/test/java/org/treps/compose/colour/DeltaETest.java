package org.treps.compose.colour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** The colour-difference yardstick the km canvas is measured with, against published values. */
class DeltaETest {
    @Test void ciede2000MatchesSharmasTestData() {
        // pairs 1, 7, 17 and 25 of Sharma, Wu and Dalal's Table 1 (a blue pair, neutrals, a large difference, a green pair)
        double[][] pairs = {
                {50.0000, 2.6772, -79.7751, 50.0000, 0.0000, -82.7485, 2.0425},
                {50.0000, 0.0000, 0.0000, 50.0000, -1.0000, 2.0000, 2.3669},
                {50.0000, 2.5000, 0.0000, 73.0000, 25.0000, -18.0000, 27.1492},
                {60.2574, -34.0099, 36.2677, 60.4626, -34.1751, 39.4387, 1.2644}};
        for (double[] p : pairs) {
            double[] a = {p[0], p[1], p[2]}, b = {p[3], p[4], p[5]};
            assertThat(DeltaE.ciede2000(a, b)).isCloseTo(p[6], within(1e-4));
            assertThat(DeltaE.ciede2000(b, a)).isCloseTo(p[6], within(1e-4));
        }
    }

    @Test void whiteIsLightness100AndBlackIs0() {
        // the sRGB matrix rows sum to the D65 white only to four places: b* of white is -0.011
        assertThat(DeltaE.lab(0xFFFFFF)).containsExactly(new double[] {100, 0, 0}, within(0.02));
        assertThat(DeltaE.lab(0x000000)).containsExactly(new double[] {0, 0, 0}, within(1e-9));
        assertThat(DeltaE.cie76(0xFFFFFF, 0x000000)).isCloseTo(100, within(0.02));
    }
}
