package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The drift test that tells a visitor from a portrait, on boxes with the jitter measured on the busy-room replays. */
class BoxDriftTest {
    /** A box of {@code width} px centred at (x, y), jittered as the still portrait's was: 0.5 px, 0.35 px, 1.5 % in width. */
    private static Box jittered(Random rng, double x, double y, double width) {
        double w = width * Math.exp(0.015 * rng.nextGaussian());
        return new Box(x + 0.5 * rng.nextGaussian() - w / 2, y + 0.35 * rng.nextGaussian() - w / 2, w, w);
    }

    @Test
    void aJitteringStillBoxNeverDrifts() {
        for (double width : new double[] {20, 64, 90}) {
            Random rng = new Random(21);
            BoxDrift d = new BoxDrift();
            for (int i = 0; i < 1800; i++) {   // a minute at 30 fps
                d.add(jittered(rng, 200, 80, width), i / 30.0);
                assertThat(d.drifted()).as("%.0f px, frame %d: significance %.2f", width, i, d.significance()).isFalse();
            }
        }
    }

    @Test
    void aSlowFarWalkerDriftsWithinEightFrames() {
        // a 20 px face 3-4 m away crossing the room at 0.4 px a frame (the slowest visitors of the busy replays)
        Random rng = new Random(22);
        BoxDrift d = new BoxDrift();
        int shown = -1;
        for (int i = 0; i < 30 && shown < 0; i++) {
            d.add(jittered(rng, 100 + 0.4 * i, 120, 20), i / 30.0);
            if (d.drifted()) shown = i;
        }
        assertThat(shown).as("frame the walk showed").isBetween(2, 8);
    }

    @Test
    void aVisitorWalkingStraightAtTheCameraDriftsBySizeAlone() {
        // the centre stays put while the face grows 1.5 % a frame (1 m to 0.6 m in a second)
        Random rng = new Random(23);
        BoxDrift d = new BoxDrift();
        int shown = -1;
        for (int i = 0; i < 30 && shown < 0; i++) {
            d.add(jittered(rng, 160, 120, 40 * Math.pow(1.015, i)), i / 30.0);
            if (d.drifted()) shown = i;
        }
        assertThat(shown).as("frame the approach showed").isBetween(2, 12);
    }

    @Test
    void twoBoxesSayNothingAndAViewCountedTwiceIsIgnored() {
        BoxDrift d = new BoxDrift();
        d.add(new Box(0, 0, 40, 40), 0);
        d.add(new Box(30, 0, 40, 40), 1 / 30.0);
        assertThat(d.significance()).isZero();
        d.add(new Box(30, 0, 40, 40), 1 / 30.0);   // the same camera view fused again
        assertThat(d.significance()).isZero();
        d.add(new Box(60, 0, 40, 40), 2 / 30.0);
        assertThat(d.drifted()).isTrue();
    }

    @Test
    void onlyTheLastWindowCounts() {
        // a visitor walked in, then has stood perfectly still for longer than the window: no drift now
        BoxDrift d = new BoxDrift();
        int i = 0;
        for (; i < 10; i++) d.add(new Box(100 + 3 * i, 50, 40, 40), i / 30.0);
        assertThat(d.drifted()).isTrue();
        for (; i < 30; i++) d.add(new Box(127, 50, 40, 40), i / 30.0);
        assertThat(d.drifted()).isFalse();
    }
}
