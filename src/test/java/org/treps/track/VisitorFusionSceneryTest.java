package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * The picker's portrait rule on fused visitors, on synthetic sightings from two cameras (no detector) whose boxes
 * jitter as the busy-room portrait's did (0.5 px in x, 0.35 px in y, 1.5 % in width): a face whose boxes never drift
 * owns the fused view for its first 0.2 s at most, also at start-up, and a slow walker owns it within a few frames
(the drift test on each camera's boxes, as in FacePicker).
 */
class VisitorFusionSceneryTest {
    private static final PinholeCamera A = VisitorFusionTimingTest.A, B = VisitorFusionTimingTest.B;

    /** One camera's sighting of an eye at {@code eye}, its pixel point and box jittered by the detector's measured noise. */
    private static Sighting seen(int camera, PinholeCamera lens, Vec eye, Random rng) {
        PixelPoint exact = lens.project(eye);
        PixelPoint px = new PixelPoint(exact.x() + 0.5 * rng.nextGaussian(), exact.y() + 0.35 * rng.nextGaussian());
        double depth = lens.depth(eye);
        double fw = 40.3 / depth * Math.exp(0.015 * rng.nextGaussian());
        return new Sighting(camera, lens, lens.ray(px, false), depth, px, new Box(px.x() - fw / 2, px.y() - fw / 3, fw, fw));
    }

    /** Both cameras' views of one moment, each with the sightings of the given eyes. */
    private static List<CameraView> moment(int i, List<Vec> eyes, Random rng) {
        List<CameraView> views = new ArrayList<>();
        int camera = 0;
        for (PinholeCamera lens : new PinholeCamera[] {A, B}) {
            List<Sighting> s = new ArrayList<>();
            for (Vec eye : eyes) s.add(seen(camera, lens, eye, rng));
            views.add(new CameraView(camera++, i, Math.round(i / 30.0 * 1e9), s, 1));
        }
        return views;
    }

    @Test
    void aPortraitAcrossTheRoomOwnsTheFusedViewForItsFirstSixFramesOnly() {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        Random rng = new Random(41);
        Vec portrait = new Vec(0.3, 0.2, 2.5);
        for (int i = 0; i < 300; i++) {
            FusedEvent e = fusion.update(moment(i, List.of(portrait), rng));
            if (i < 6) assertThat(e.detected()).as("frame %d: it might be a visitor standing there at start-up", i).isTrue();
            else assertThat(e.detected()).as("frame %d: scenery owns nothing", i).isFalse();
        }
    }

    @Test
    void aSlowWalkerBesideThePortraitOwnsTheFusedViewWithinAFewFrames() {
        VisitorFusion fusion = new VisitorFusion(CameraSettings.defaults());
        Random rng = new Random(42);
        // nearer than the visitor, so it gets the empty room at start-up, until it is known not to move
        Vec portrait = new Vec(0.3, 0.2, 1.8);
        int missed = 0, lastMissed = -1, onPortrait = 0;
        for (int i = 0; i < 90; i++) {
            // 2 m away, walking 10 cm a second (about 0.4 px a frame in these cameras, as the busy replays' far visitors)
            Vec visitor = new Vec(-0.4 + 0.1 * i / 30.0, 0.1, 2.0);
            FusedEvent e = fusion.update(moment(i, List.of(portrait, visitor), rng));
            if (!e.detected()) {
                missed++;
                lastMissed = i;
            } else if (e.rawEye().distance(portrait) < 0.2) onPortrait++;
        }
        assertThat(onPortrait).as("frames the portrait owned").isLessThanOrEqualTo(6);
        assertThat(missed).as("frames without an owner").isLessThanOrEqualTo(3);
        assertThat(lastMissed).as("the last of them").isLessThan(10);
    }
}
