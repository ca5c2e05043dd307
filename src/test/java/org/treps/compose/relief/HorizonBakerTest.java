package org.treps.compose.relief;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.filters.FilterChain;
import org.treps.model.HeightMap;

/** The line-sweep horizon bake against brute force, and the shapes the issue names: a wall, a pit, a flat field. */
class HorizonBakerTest {
    @Test void matchesABruteForceSearchOnARandomField() {
        Random random = new Random(10);
        int w = 37, h = 23;
        float[] d = new float[w * h];
        for (int i = 0; i < d.length; i++) d[i] = random.nextFloat();
        HeightMap map = new HeightMap(w, h, d);
        double depth = 5;
        HorizonMap baked = HorizonBaker.bake(map, depth);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                for (int k = 0; k < HorizonMap.DIRECTIONS; k++) {
                    assertThat(baked.stored(x, y, k)).as("texel %d,%d azimuth %d", x, y, k)
                            .isCloseTo(HorizonMap.encode(bruteForce(map, depth, x, y, k)), offset(1));
                }
    }

    /** Every texel along the azimuth, the steepest rise wins. */
    private static double bruteForce(HeightMap map, double depth, int x, int y, int k) {
        int dx = HorizonMap.STEPS[k][0], dy = HorizonMap.STEPS[k][1];
        double best = 0, z = map.get(x, y) * depth;
        for (int s = 1; ; s++) {
            int qx = x + s * dx, qy = y + s * dy;
            if (qx < 0 || qy < 0 || qx >= map.width() || qy >= map.height()) return best;
            double rise = map.get(qx, qy) * depth - z, run = s * Math.hypot(dx, dy);
            if (rise > 0) best = Math.max(best, rise / Math.hypot(rise, run));
        }
    }

    @Test void aWallCastsItsHorizonOnlyOnTheSideFacingIt() {
        HeightMap map = new HeightMap(60, 8);
        for (int y = 0; y < 8; y++) for (int x = 20; x < 26; x++) map.set(x, y, 1);
        HorizonMap baked = HorizonBaker.bake(map, 8);
        // 10 px left of the wall, looking right (azimuth 0): the wall's top 8 px up and 10 px away
        assertThat(baked.sine(10, 4, 0)).isCloseTo(8 / Math.hypot(8, 10), offset(0.01));
        assertThat(baked.sine(10, 4, 4)).isZero();
        assertThat(baked.sine(40, 4, 0)).isZero();
        assertThat(baked.sine(22, 4, 0)).isZero();   // on top of the wall nothing rises
    }

    @Test void aPitIsOccludedMostInItsCornersAndAFlatFieldNotAtAll() {
        HeightMap map = new HeightMap(64, 64);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) map.set(x, y, x >= 22 && x < 42 && y >= 22 && y < 42 ? 0 : 1);
        HeightMap ao = HorizonBaker.bake(map, 8).ambientOcclusion();
        float open = ao.get(5, 5), centre = ao.get(32, 32), corner = ao.get(22, 22);
        assertThat(open).isEqualTo(1f);
        assertThat(centre).isLessThan(open);
        assertThat(corner).isLessThan(centre - 0.05f);
        HeightMap flat = HorizonBaker.bake(new HeightMap(40, 30), 8).ambientOcclusion();
        for (float v : flat.data()) assertThat(v).isEqualTo(1f);
    }

    @Test void theDepthIsTheChainsNormalMapStrength() {
        assertThat(ReliefDepth.of(FilterChain.EMPTY)).isEqualTo(8);
        assertThat(ReliefDepth.of(new FilterChain(java.util.List.of(),
                java.util.List.of(new org.treps.filters.NormalMapFilter(org.treps.filters.NormalMapFilter.Method.SOBEL, 3,
                        org.treps.filters.Edges.CLAMP, org.treps.model.YAxis.UP))))).isEqualTo(3);
    }
}
