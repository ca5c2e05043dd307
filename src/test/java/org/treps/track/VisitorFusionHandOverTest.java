package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * A second camera joining a visitor one camera has followed alone, on exact synthetic sightings (exact rays, face-size
 * depths 4 % long): the visitor walks across at 1.2 m/s and brakes to a stop just as the second camera sees her, so the
 * velocity the fusion estimates (low-passed, it lags a change of speed) is off at the hand-over. The step the hand-over
 * carries over must be the two estimates' difference at that moment (the one camera's range against the triangulated
 * point), not the last one-camera point extrapolated by that lagging velocity: on the walk-up replay at 640x360 the
 * extrapolation made a 3.8 cm step of points 1.5 and 1.1 cm off the truth.
 */
class VisitorFusionHandOverTest {
    static final PinholeCamera A = new PinholeCamera(new CameraPose(-0.45, 0.36, 0.02, -15, -8), 70, 320, 240);
    static final PinholeCamera B = new PinholeCamera(new CameraPose(0.45, 0.36, 0.02, -15, -8), 70, 320, 240);
    static final double SPEED = 1.2, BRAKE_AT = 0.9, STOP_AFTER = 0.3;
    /** Camera B sees the visitor from this frame on: the moment she has stopped. */
    static final int JOIN = 36;

    /** Walks along x at 1.2 m/s, then brakes evenly to a stop 0.3 s later, at 1.8 m from the screen. */
    static Vec walker(double t) {
        double s = Math.min(Math.max(0, t - BRAKE_AT), STOP_AFTER);
        double x = -1.4 + SPEED * Math.min(t, BRAKE_AT) + SPEED * s - 0.5 * (SPEED / STOP_AFTER) * s * s;
        return new Vec(x, 0.08, 1.8);
    }

    static Sighting sighting(int camera, PinholeCamera lens, Vec eye) {
        PixelPoint px = lens.project(eye);
        double depth = lens.depth(eye) * 1.04, fw = 2.25 * lens.focalPixels() * 0.063 / depth;
        return new Sighting(camera, lens, lens.ray(px, false), depth, px, new Box(px.x() - fw / 2, px.y() - fw / 4, fw, fw));
    }

    /** Each frame's fused event: camera A throughout, camera B too from {@code join} on (never when negative). */
    static List<FusedEvent> run(int join) {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        List<FusedEvent> out = new ArrayList<>();
        for (int i = 0; i < JOIN + 10; i++) {
            double t = i / 30.0;
            long nanos = Math.round(t * 1e9);
            List<CameraView> views = new ArrayList<>();
            views.add(new CameraView(0, i, nanos, List.of(sighting(0, A, walker(t))), 1));
            views.add(new CameraView(1, i, nanos, join >= 0 && i >= join ? List.of(sighting(1, B, walker(t))) : List.of(), 1));
            out.add(fusion.update(views));
        }
        return out;
    }

    @Test void theStepAtAHandOverIsTheEstimatesDifferenceAtThatMoment() {
        List<FusedEvent> alone = run(-1), joined = run(JOIN);
        FusedEvent a = alone.get(JOIN), j = joined.get(JOIN);
        assertThat(a.cameras()).containsExactly(0);
        assertThat(j.cameras()).containsExactly(0, 1);
        assertThat(j.triangulated()).isTrue();
        // the one camera's point this moment is some centimetres off (its face reads 4 % long), the triangulated one is not
        Vec truth = walker(JOIN / 30.0);
        assertThat(a.rawEye().distance(truth)).isGreaterThan(0.02);
        assertThat(j.rawEye().distance(truth)).isLessThan(0.002);
        // the shown eye goes on from where the one camera alone would have put it now (extrapolating by the lagging
        // velocity put it 1.6 cm from there, and further from the truth than the one camera alone)
        assertThat(j.eye().distance(a.eye())).isLessThan(0.002);
        // and the step fades to the triangulated point at the blend's pace, so within five frames it is within 5 mm (6.8 mm)
        assertThat(joined.get(JOIN + 5).eye().distance(walker((JOIN + 5) / 30.0))).isLessThan(0.005);
    }
}
