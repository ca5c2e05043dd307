package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.model.CameraSettings;
import org.treps.track.Box;
import org.treps.track.DistanceEstimator;
import org.treps.track.FaceCandidate;

/** The face's distance in the web page's camera trace ({@code window.treps.cameraTrace()}), held to the desktop's. */
final class WebPageDistances {
    private WebPageDistances() {}

    /** One frame: time (s), face box (null: no face), distance as measured (NaN: no face) and as smoothed (NaN: no face yet), m. */
    record Frame(double t, Box face, double raw, double smoothed) {}

    static List<Frame> of(Object trace) {
        List<Frame> out = new ArrayList<>();
        for (Object o : (List<?>) trace) {
            Map<?, ?> m = (Map<?, ?>) o;
            List<?> f = (List<?>) m.get("face");
            Box face = f == null ? null : new Box(number(f.get(0)), number(f.get(1)), number(f.get(2)), number(f.get(3)));
            out.add(new Frame(number(m.get("t")), face, number(m.get("rawDistance")), number(m.get("distance"))));
        }
        return out;
    }

    /**
     * Every frame's distance as the desktop's: the raw one as {@code DistanceEstimator.measure} gives for the page's face
     * box in a frame {@code frameWidth} wide with the kiosk's default settings, and the smoothed one as a
     * {@code DistanceEstimator} fed the page's own raw distances and clock gives (within 1e-9 of it, relative).
     */
    static void assertAsTheDesktops(List<Frame> frames, int frameWidth) {
        CameraSettings d = CameraSettings.defaults();
        DistanceEstimator desktop = new DistanceEstimator();
        for (int i = 0; i < frames.size(); i++) {
            Frame f = frames.get(i);
            if (f.face() == null) assertThat(f.raw()).as("frame %d at %.3f s: no face, no distance measured", i, f.t()).isNaN();
            else {
                double measured = DistanceEstimator.measure(new FaceCandidate(f.face(), 1, null, null), frameWidth, d);
                assertThat(Math.abs(f.raw() - measured)).as("frame %d at %.3f s: page's raw distance %s m, desktop's %s m", i, f.t(), f.raw(), measured)
                        .isLessThanOrEqualTo(1e-9 * measured);
            }
            double expected = desktop.update(f.raw(), f.t());
            if (Double.isNaN(expected)) assertThat(f.smoothed()).as("frame %d at %.3f s: no distance before a first face", i, f.t()).isNaN();
            else assertThat(Math.abs(f.smoothed() - expected)).as("frame %d at %.3f s: page's smoothed distance %s m, desktop's %s m", i, f.t(),
                    f.smoothed(), expected).isLessThanOrEqualTo(1e-9 * expected);
        }
    }

    /** How far a series moves in all from frame to frame (NaNs skipped): its wobble, for a still face. */
    static double travel(List<Frame> frames, boolean smoothed) {
        double sum = 0, last = Double.NaN;
        for (Frame f : frames) {
            double v = smoothed ? f.smoothed() : f.raw();
            if (Double.isNaN(v)) continue;
            if (!Double.isNaN(last)) sum += Math.abs(v - last);
            last = v;
        }
        return sum;
    }

    private static double number(Object o) { return o instanceof Number n ? n.doubleValue() : Double.NaN; }
}
