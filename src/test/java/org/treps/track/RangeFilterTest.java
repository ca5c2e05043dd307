package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The one-camera range filter on synthetic face-size ranges: it follows a walk, and a run of long sizes is no stride. */
class RangeFilterTest {
    static final double DT = 1 / 30.0;

    @Test void followsAnApproachMoreCloselyThanTheFaceSizes() {
        RangeFilter f = new RangeFilter();
        Random random = new Random(24);
        f.start(0, 3.0, 0, 0.2, EyePlacement.NEW_RATE_SD_MPS);
        double squares = 0, faceSquares = 0;
        int n = 0;
        for (int i = 1; i <= 90; i++) {
            double truth = 3.0 - 0.5 * i * DT;   // walking up at 0.5 m/s
            double measured = truth * (1 + 0.04 * random.nextGaussian());
            f.update(DT, measured, measured * 0.04);
            if (i < 30) continue;   // settled
            squares += Math.pow(f.range() - truth, 2);
            faceSquares += Math.pow(measured - truth, 2);
            n++;
        }
        assertThat(Math.sqrt(squares / n)).isLessThan(0.6 * Math.sqrt(faceSquares / n));
        assertThat(f.rate()).isCloseTo(-0.5, within(0.25));
    }

    @Test void aRunOfLongFaceSizesIsNoStrideFasterThanAWalk() {
        RangeFilter f = new RangeFilter();
        f.start(0, 2.0, 0, EyePlacement.TRIANGULATED_RANGE_SD_M, EyePlacement.CARRIED_RATE_SD_MPS);
        // a still visitor at 2 m, and eight frames in a row whose 20 px face reads 15 % long (sd 7.5 % each)
        for (int i = 0; i < 8; i++) f.update(DT, 2.3, 2.3 * EyePlacement.FACE_WIDTH_NOISE_PX / 20);
        assertThat(Math.abs(f.rate())).isLessThanOrEqualTo(RangeFilter.WALK_SPEED_MPS);
        // eight frames are a quarter of a second: less than the 30 cm the sizes say (a walk could have gone 40 cm)
        assertThat(f.range() - 2.0).isLessThan(0.25);
        // and a frame far off (a blink, a cut box) moves it at most three standard deviations' worth
        RangeFilter g = new RangeFilter();
        g.start(0, 2.0, 0, EyePlacement.TRIANGULATED_RANGE_SD_M, EyePlacement.CARRIED_RATE_SD_MPS);
        g.update(DT, 4.0, 0.15);
        assertThat(g.range()).isLessThan(2.0 + 0.05);
    }

    @Test void withoutASizeTheRangeWalksOnAtItsRate() {
        RangeFilter f = new RangeFilter();
        f.start(1, 2.0, 0.3, EyePlacement.TRIANGULATED_RANGE_SD_M, EyePlacement.CARRIED_RATE_SD_MPS);
        f.predict(0.5);
        assertThat(f.range()).isCloseTo(2.15, within(1e-9));
        assertThat(f.camera()).isEqualTo(1);
    }
}
