package org.treps.compose.relief;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;

/** The paint's roughness: the base on a smooth surface, rougher where the normals spread within a texel's neighbourhood. */
class PaintRoughnessTest {
    @Test void aFlatOrEvenlyTiltedSurfaceHasTheBaseRoughness() {
        NormalMap flat = NormalMap.flat(5, 4);
        for (float r : PaintRoughness.of(flat, 0.6)) assertThat((double) r).isCloseTo(0.6, within(1e-6));
        NormalMap tilted = new NormalMap(5, 4, new float[5 * 4 * 3]);
        double s = Math.sqrt(0.5);
        for (int y = 0; y < 4; y++) for (int x = 0; x < 5; x++) tilted.set(x, y, (float) s, 0, (float) s);
        for (float r : PaintRoughness.of(tilted, 0.3)) assertThat((double) r).isCloseTo(0.3, within(1e-5));
    }

    @Test void ridgesFinerThanATexelReadRougherAsToksvigSays() {
        // columns alternate between normals tilted 30 degrees left and right: the 3x3 mean is shorter than 1
        int w = 6, h = 3;
        NormalMap ridged = new NormalMap(w, h, new float[w * h * 3]);
        double sin = 0.5, cos = Math.sqrt(0.75);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) ridged.set(x, y, (float) (x % 2 == 0 ? sin : -sin), 0, (float) cos);
        float[] r = PaintRoughness.of(ridged, 0.6);
        // an inner texel: 2 columns of one tilt, 1 of the other -> mean (sin/3, 0, cos), variance (1 - L) / L
        double length = Math.sqrt(sin * sin / 9 + cos * cos), variance = (1 - length) / length;
        assertThat((double) r[1 * w + 2]).isCloseTo(Math.pow(Math.pow(0.6, 4) + variance, 0.25), within(1e-5)).isGreaterThan(0.6);
    }
}
