package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;

/** Loss and recovery timing, driven by exact timestamps (10 Hz), no images. */
class PoseSmootherTest {
    private static final PixelPoint CENTRE = new PixelPoint(160, 120);
    private static final PixelPoint FACE = new PixelPoint(100, 90);

    private static PoseSmoother tracking() {
        PoseSmoother s = new PoseSmoother(1.0, 0.01, 1.0, 2.0, CENTRE);
        for (int i = 0; i <= 20; i++) s.update(FACE, i / 10.0); // 2 s: glide in and settle
        assertThat(s.state()).isEqualTo(TrackState.TRACKING);
        return s;
    }

    @Test
    void restsAtTheCentreBeforeAnyFace() {
        PoseSmoother s = new PoseSmoother(1, 0, 1, 1, CENTRE);
        assertThat(s.update(null, 0)).isEqualTo(CENTRE);
        assertThat(s.state()).isEqualTo(TrackState.CENTRED);
    }

    @Test
    void firstFaceIsReachedByAGlideNotAJump() {
        PoseSmoother s = new PoseSmoother(1.0, 0.01, 1.0, 2.0, CENTRE);
        assertThat(s.update(FACE, 0)).isEqualTo(CENTRE);
        PixelPoint previous = CENTRE;
        for (int i = 1; i <= 5; i++) {
            PixelPoint p = s.update(FACE, i / 10.0);
            assertThat(p.distance(FACE)).isLessThan(previous.distance(FACE));
            previous = p;
        }
        assertThat(previous.distance(FACE)).isLessThan(1e-9);
        assertThat(s.state()).isEqualTo(TrackState.TRACKING);
    }

    @Test
    void holdsThenEasesThenRests() {
        PoseSmoother s = tracking();
        PixelPoint held = s.output();
        double lostAt = 2.1;
        for (double t = lostAt; t < lostAt + 0.95; t += 0.1) {
            assertThat(s.update(null, t)).isEqualTo(held);
            assertThat(s.state()).isEqualTo(TrackState.HOLDING);
        }
        // halfway through the ease the smoothstep is at one half
        s.update(null, lostAt + 1.5);
        PixelPoint mid = s.update(null, lostAt + 2.0);
        assertThat(s.state()).isEqualTo(TrackState.EASING);
        assertThat(mid.x()).isCloseTo((held.x() + CENTRE.x()) / 2, offset(1e-9));
        assertThat(s.update(null, lostAt + 3.0)).isEqualTo(CENTRE);
        assertThat(s.state()).isEqualTo(TrackState.CENTRED);
    }

    @Test
    void aShortDropoutIsBridgedWithoutAGlide() {
        PoseSmoother s = tracking();
        s.update(null, 2.1);
        s.update(FACE, 2.2);
        assertThat(s.state()).isEqualTo(TrackState.TRACKING);
    }

    @Test
    void recoveryWhileEasingStartsWhereThePointIs() {
        PoseSmoother s = tracking();
        for (double t = 2.1; t < 3.65; t += 0.1) s.update(null, t);
        assertThat(s.state()).isEqualTo(TrackState.EASING);
        PixelPoint now = s.output();
        PixelPoint elsewhere = new PixelPoint(220, 140);
        assertThat(s.update(elsewhere, 3.7)).isEqualTo(now);
        assertThat(s.state()).isEqualTo(TrackState.RECOVERING);
        double total = now.distance(elsewhere);
        PixelPoint previous = now;
        for (int i = 1; i <= 5; i++) {
            PixelPoint p = s.update(elsewhere, 3.7 + i / 10.0);
            assertThat(p.distance(previous)).isLessThan(total * 0.4); // smoothstep's steepest 0.1 s of 0.5 s is 0.3
            previous = p;
        }
        assertThat(previous.distance(elsewhere)).isLessThan(1e-6);
        assertThat(s.state()).isEqualTo(TrackState.TRACKING);
    }

    @Test
    void smoothstepIsContinuousAndFlatAtTheEnds() {
        assertThat(PoseSmoother.smoothstep(-1)).isZero();
        assertThat(PoseSmoother.smoothstep(0.5)).isEqualTo(0.5);
        assertThat(PoseSmoother.smoothstep(2)).isEqualTo(1.0);
        assertThat(PoseSmoother.smoothstep(0.01)).isLessThan(0.001);
        assertThat(1 - PoseSmoother.smoothstep(0.99)).isLessThan(0.001);
    }

    @Test
    void movingTheCentreMovesARestingPoint() {
        PoseSmoother s = new PoseSmoother(1, 0, 1, 1, CENTRE);
        s.update(null, 0);
        s.centre(new PixelPoint(10, 20));
        assertThat(s.update(null, 0.1)).isEqualTo(new PixelPoint(10, 20));
    }
}
