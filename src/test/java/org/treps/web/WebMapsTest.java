package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/** The horizon bytes' rounding: which canvases get it, and that it rounds to the nearest of evenly spaced levels. */
class WebMapsTest {
    @Test void horizonBytesRoundToTheNearestOfSixteenEvenLevelsKeepingOpenSkyAndZenith() {
        byte[] all = new byte[256];
        for (int v = 0; v < 256; v++) all[v] = (byte) v;
        byte[] q = WebMaps.quantised(all, 16);
        TreeSet<Integer> values = new TreeSet<>();
        for (int v = 0; v < 256; v++) {
            int r = q[v] & 0xff;
            values.add(r);
            assertThat(r % 17).as("a level of 0, 17, ..., 255").isZero();
            assertThat(Math.abs(r - v)).as("the nearest level to " + v).isLessThanOrEqualTo(8);
        }
        assertThat(values).hasSize(16).startsWith(0).endsWith(255);
        assertThat(WebMaps.quantised(all, 256)).isEqualTo(all);
    }

    @Test void smallCanvasesKeepTheDesktopsBytesLargerOnesAreRoundedThenShrunk() {
        assertThat(WebMaps.horizonLevels(512, 512)).isEqualTo(256);
        assertThat(WebMaps.horizonLevels(1024, 768)).isEqualTo(WebMaps.HORIZON_LEVELS);
        assertThat(WebMaps.horizonFactor(1024, 768)).as("the sample at full size").isEqualTo(1);
        assertThat(WebMaps.horizonFactor(2048, 2048)).isEqualTo(2);
    }
}
