package org.treps.compose.colour;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The table against the curve it was made from: the same level everywhere, at the steps above all. */
class SrgbLevelTableTest {
    @Test void eachStepIsWhereTheCurvesLevelStepsUp() {
        for (int k = 1; k < 256; k++) {
            double s = SrgbLevelTable.step(k);
            assertThat(Srgb.level(s)).as("level at step %d", k).isEqualTo(k);
            assertThat(Srgb.level(Math.nextDown(s))).as("level just below step %d", k).isEqualTo(k - 1);
        }
    }

    @Test void equalsTheCurveAroundEveryStepAndOnSeededRandomValues() {
        for (int k = 1; k < 256; k++) {
            double v = SrgbLevelTable.step(k);
            for (int i = 0; i < 4; i++) v = Math.nextDown(v);
            for (int i = 0; i < 8; i++, v = Math.nextUp(v)) assertThat(SrgbLevelTable.level(v)).as("%s", v).isEqualTo(Srgb.level(v));
        }
        for (int i = 0; i <= SrgbLevelTable.CELLS; i++) {   // the grid's edges
            double edge = (double) i / SrgbLevelTable.CELLS;
            assertThat(SrgbLevelTable.level(edge)).as("%s", edge).isEqualTo(Srgb.level(edge));
            assertThat(SrgbLevelTable.level(Math.nextDown(edge))).as("below %s", edge).isEqualTo(Srgb.level(Math.nextDown(edge)));
        }
        SplittableRandom random = new SplittableRandom(24);
        for (int i = 0; i < 200_000; i++) {
            double v = random.nextDouble(-0.1, 1.1);
            assertThat(SrgbLevelTable.level(v)).as("%s", v).isEqualTo(Srgb.level(v));
        }
        for (double v : new double[] {0, -0.0, 1, -1, 2, Double.MIN_VALUE, Math.nextDown(1.0), Double.NaN})
            assertThat(SrgbLevelTable.level(v)).as("%s", v).isEqualTo(Srgb.level(v));
    }
}
