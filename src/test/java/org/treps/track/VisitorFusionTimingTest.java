package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraPose;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * Pairing in time, on exact synthetic sightings (no detector): two cameras whose frames are not taken together see a
 * visitor walking across at 0.5 m/s. Fusing each new frame with the other camera's older one as if both were taken now puts
 * the eye where neither ray passes; bringing the older ray forward by the visitor's velocity puts it back.
 */
class VisitorFusionTimingTest {
    static final PinholeCamera A = new PinholeCamera(new CameraPose(-0.45, 0.36, 0.02, 15, -8), 70, 320, 240);
    static final PinholeCamera B = new PinholeCamera(new CameraPose(0.45, 0.36, 0.02, -15, -8), 70, 320, 240);

    static Vec eyeAt(double t) { return new Vec(-0.5 + 0.5 * t, 0.08, 1.5); }

    /** What a camera sees of the eye at time t: its exact ray and the face-size depth 5 % long (as BlazeFace's is). */
    static CameraView view(int camera, PinholeCamera lens, int index, double t) {
        Vec eye = eyeAt(t);
        PixelPoint px = lens.project(eye);
        double depth = lens.depth(eye) * 1.05;
        double fw = 40.3 / depth;
        Sighting s = new Sighting(camera, lens, lens.ray(px, false), depth, px, new Box(px.x() - fw / 2, px.y() - fw / 3, fw, fw));
        return new CameraView(camera, index, Math.round(t * 1e9), List.of(s), 1);
    }

    /** The largest triangulated raw error after the first second, with camera B's frames {@code lagSeconds} after A's. */
    static double worstError(double lagSeconds) {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        double worst = 0;
        List<FusedEvent> events = new ArrayList<>();
        for (int i = 0; i < 60; i++) {
            double t = i / 30.0;
            FusedEvent a = fusion.update(view(0, A, i, t));
            FusedEvent b = fusion.update(view(1, B, i, t + lagSeconds));
            if (t < 1) continue;
            for (FusedEvent e : new FusedEvent[] {a, b}) {
                assertThat(e.triangulated()).as("frame %d", i).isTrue();
                worst = Math.max(worst, e.rawEye().distance(eyeAt(e.seconds())));
                events.add(e);
            }
        }
        return worst;
    }

    @Test void framesTakenTogetherMeet() {
        // B's frame meets A's of the same moment exactly; A's next frame meets B's, a period old and brought forward
        assertThat(worstError(0)).isLessThan(0.001);
    }

    @Test void anOlderFrameIsBroughtForwardByTheVisitorsVelocity() {
        // 12 ms (within half a period) and 25 ms (older): the older ray moved by velocity x age, so the eye is within
        // 2 mm of where the visitor is at the newer frame's time; unmoved, the rays would miss it by about half the
        // visitor's step in that time (3 and 6 mm)
        assertThat(worstError(0.012)).isLessThan(0.002);
        assertThat(worstError(0.025)).isLessThan(0.002);
    }

    @Test void aViewOlderThanOneAndAHalfPeriodsDoesNotCount() {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        for (int i = 0; i < 30; i++) {
            fusion.update(view(0, A, i, i / 30.0));
            fusion.update(view(1, B, i, i / 30.0));
        }
        // camera B stops delivering; 60 ms later (1.8 periods) only camera A counts
        FusedEvent e = fusion.update(view(0, A, 30, 29 / 30.0 + 0.06));
        assertThat(e.cameras()).containsExactly(0);
        assertThat(e.triangulated()).isFalse();
    }
}
