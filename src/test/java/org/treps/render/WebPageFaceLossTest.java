package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.CameraSettings;
import org.treps.track.DistanceEstimator;
import org.treps.track.PixelPoint;
import org.treps.track.PoseSmoother;
import org.treps.track.TrackState;
import org.treps.web.Chromium;
import org.treps.web.WebScene;

/**
 * "Use camera" when the face leaves and comes back, in Chromium with its fake camera playing the {@code loss} replay:
 * the page holds the last eye, eases to the rest point, and glides back to the face found again, frame for frame as
 * the desktop's {@code PoseSmoother} does on the same detections; the face's distance is smoothed, held and started
 * afresh as the desktop's {@code DistanceEstimator} does.
 */
class WebPageFaceLossTest {
    /**
     * The replay's 25 frames without a face (truth.csv: frames 15-39) played at 6 frames a second last 4.2 s, longer
     * than hold and ease together (2.5 s), so the eye comes to rest before the face returns; at the replay's own
     * 10 frames a second they last exactly 2.5 s and the eye would never get there.
     */
    static final int FPS = 6;
    /**
     * Measured distances (m, null: no face) and times (s): steady frames, a dropout of 0.3 s, a face back after 0.5 s
     * (afresh) and after 0.45 s (carried on), a clock gone back (afresh), a face back after 1 s (afresh).
     */
    static final String GAPS = "[[0.6, 10], [0.62, 10.033], [0.59, 10.067], [null, 10.2], [0.7, 10.367], [0.71, 10.4], [null, 10.6],"
            + " [0.5, 10.9], [0.52, 10.933], [0.8, 11.383], [0.4, 11.2], [0.42, 11.233], [null, 11.8], [0.9, 12.233]]";
    @TempDir Path dir;

    /** One frame the page's smoother saw. */
    record Seen(double t, PixelPoint raw, PixelPoint out, TrackState state, double[] eye) {}

    @Test void theEyeHoldsEasesToRestAndGlidesBackAsTheDesktopsSmootherDoes() throws Exception {
        Chromium.assumeAvailable();
        Path y4m = WebPageCameraTest.y4m(dir, "loss", 0, FPS);
        // every wait is on the page's own state: until the smoother has been through a whole loss and is tracking again
        String lossAndReturn = "new Promise((resolve, reject) => { const t0 = performance.now(), seen = [];"
                + " const want = ['tracking', 'holding', 'easing', 'centred', 'tracking'];"
                + " (function poll() { const c = window.treps.camera();"
                + "   if (c.state !== seen[seen.length - 1]) seen.push(c.state);"
                + "   let k = 0; for (const s of seen) if (s === want[k]) k++;"
                + "   if (k === want.length) resolve({ seen: seen, camera: c, trace: window.treps.cameraTrace() });"
                + "   else if (performance.now() - t0 > 60000) reject(new Error('no loss and return in 60 s, states ' + seen.join(' ')));"
                + "   else setTimeout(poll, 20); })(); })";
        Chromium.Page p = Chromium.open(WebPageCameraTest.page(dir).resolve("index.html").toUri().toString(), WebPageCameraTest.W,
                WebPageCameraTest.H, List.of(Chromium.step("evaluate", "expression", "document.getElementById('camera').click()"),
                        Chromium.step("evaluate", "expression", lossAndReturn),
                        Chromium.step("evaluate", "expression", "window.treps.smoothDistances(" + GAPS + ")")), WebPageCameraTest.fakeCamera(y4m), dir);
        assertThat(p.errors()).isEmpty();
        @SuppressWarnings("unchecked") Map<String, Object> result = (Map<String, Object>) p.result(1).get("value");
        @SuppressWarnings("unchecked") Map<String, Object> camera = (Map<String, Object>) result.get("camera");
        List<Seen> trace = trace(result.get("trace"));
        PixelPoint rest = point(camera.get("rest"));
        assertThat(rest).as("the rest point: the calibrated centre of the 320x240 frame").isEqualTo(new PixelPoint(160, 120));

        // the naive reference: the desktop's smoother on the page's own detections and clock gives the same eye and state
        CameraSettings d = CameraSettings.defaults();
        PoseSmoother desktop = new PoseSmoother(d.minCutoffHz(), d.beta(), d.holdSeconds(), d.easeSeconds(), rest);
        for (int i = 0; i < trace.size(); i++) {
            Seen s = trace.get(i);
            PixelPoint expected = desktop.update(s.raw(), s.t());
            assertThat(s.state()).as("frame %d at %.3f s: state", i, s.t()).isEqualTo(desktop.state());
            assertThat(s.out().distance(expected)).as("frame %d at %.3f s: page's eye %s, desktop's %s", i, s.t(), s.out(), expected)
                    .isLessThan(1e-9);
        }

        // the distance: as the desktop's estimator on the page's own measurements and clock, held while the face is away
        // and started afresh at the face found again 4 s later
        List<WebPageDistances.Frame> distances = WebPageDistances.of(result.get("trace"));
        WebPageDistances.assertAsTheDesktops(distances, (int) Math.round(rest.x() / d.centreX()));

        // gaps the replay cannot give (its 4.2 s one leaves nothing of the old distance either way): the same as the desktop
        List<?> smoothed = (List<?>) p.result(2).get("value");
        DistanceEstimator estimator = new DistanceEstimator();
        List<?> gaps = (List<?>) org.treps.io.Json.read(GAPS);
        for (int i = 0; i < gaps.size(); i++) {
            List<?> g = (List<?>) gaps.get(i);
            double m = g.get(0) == null ? Double.NaN : ((Number) g.get(0)).doubleValue(), t = ((Number) g.get(1)).doubleValue();
            double expected = estimator.update(m, t), page = ((Number) smoothed.get(i)).doubleValue();
            assertThat(Math.abs(page - expected)).as("measured %s m at %s s: page's %s m, desktop's %s m", g.get(0), t, page, expected)
                    .isLessThanOrEqualTo(1e-9 * expected);
        }

        // the loss: the run of holding frames that the first easing one follows (a detector dropout earlier holds too)
        int easing = first(trace, 0, TrackState.EASING), holding = easing;
        while (trace.get(holding - 1).state() == TrackState.HOLDING) holding--;
        Seen before = trace.get(holding - 1), lostAt = trace.get(holding);
        for (Seen s : trace.subList(holding, easing)) {
            assertThat(s.raw()).as("no face while holding").isNull();
            assertThat(s.out()).as("held at %.3f s", s.t()).isEqualTo(before.out());
            assertThat(s.eye()).as("the eye drawn while holding").containsExactly(before.eye());
        }
        assertThat(trace.get(easing).t() - lostAt.t()).as("held for the hold time").isGreaterThanOrEqualTo(d.holdSeconds());
        int centred = first(trace, easing, TrackState.CENTRED);
        double last = before.out().distance(rest);
        for (Seen s : trace.subList(easing, centred)) {
            double left = s.out().distance(rest);
            assertThat(left).as("easing at %.3f s: nearer the rest point every frame", s.t()).isLessThan(last);
            // on the straight line from the held eye to the rest point
            assertThat(before.out().distance(s.out()) + left).isCloseTo(before.out().distance(rest), offset(1e-9));
            last = left;
        }
        Seen atRest = trace.get(centred);
        assertThat(atRest.t() - lostAt.t()).as("at rest after hold and ease").isGreaterThanOrEqualTo(d.holdSeconds() + d.easeSeconds());
        assertThat(atRest.out()).isEqualTo(rest);
        // the rest view: the eye straight before the screen's centre (the kiosk's camera sits above it), as far as the face was
        assertThat(atRest.eye()[0]).as("eye across at rest, canvas widths").isCloseTo(0.5, offset(1e-9));
        assertThat(atRest.eye()[2]).as("eye distance at rest").isEqualTo(before.eye()[2]);

        // the return: the first frame with the face again shows the rest point still, then the eye glides to the face
        int back = centred;
        while (trace.get(back).raw() == null) back++;
        for (WebPageDistances.Frame f : distances.subList(holding, back))
            assertThat(f.smoothed()).as("the distance while the face is away at %.3f s", f.t()).isEqualTo(distances.get(holding - 1).smoothed());
        assertThat(distances.get(back).smoothed()).as("the face back after %.1f s: its distance afresh", trace.get(back).t() - lostAt.t())
                .isEqualTo(distances.get(back).raw()).isNotEqualTo(distances.get(holding - 1).smoothed());
        assertThat(trace.get(back).state()).isEqualTo(TrackState.RECOVERING);
        assertThat(trace.get(back).out()).as("the first frame with the face back: no jump at all").isEqualTo(rest);
        int tracking = first(trace, back, TrackState.TRACKING);
        assertThat(trace.get(tracking).t() - trace.get(back).t()).as("the glide's length").isGreaterThanOrEqualTo(WebScene.RECOVER_SECONDS);
        double face = trace.get(tracking).raw().distance(rest), largest = 0;
        for (int k = back + 1; k <= tracking; k++) {
            Seen s = trace.get(k);
            double step = s.out().distance(trace.get(k - 1).out()), dt = s.t() - trace.get(k - 1).t();
            // a smoothstep glide moves at most 1.5 times its mean pace, (distance / glide time) x frame interval; the
            // face itself moves too, here by at most its step in, 6 px a replay frame (truth.csv), taken as 12
            assertThat(step).as("glide step at %.3f s (%.3f s after the last frame), the face %.1f px away", s.t(), dt, face)
                    .isLessThanOrEqualTo(1.5 * face * dt / WebScene.RECOVER_SECONDS + 12 * FPS * dt);
            largest = Math.max(largest, step);
        }
        assertThat(trace.get(tracking).out().distance(trace.get(tracking).raw())).as("tracking the face again, px").isLessThan(10);
        System.out.printf("web camera loss: %d frames, held %.2f s, at rest %.2f s after the loss, glide %d frames, largest step %.1f px of %.1f%n",
                trace.size(), trace.get(easing).t() - lostAt.t(), atRest.t() - lostAt.t(), tracking - back, largest, face);
    }

    private static int first(List<Seen> trace, int from, TrackState state) {
        for (int i = from; i < trace.size(); i++) if (trace.get(i).state() == state) return i;
        throw new AssertionError("no " + state + " frame after frame " + from + " of " + trace.size());
    }

    private static List<Seen> trace(Object json) {
        List<Seen> out = new ArrayList<>();
        for (Object o : (List<?>) json) {
            Map<?, ?> m = (Map<?, ?>) o;
            double[] eye = m.get("eye") == null ? null : ((List<?>) m.get("eye")).stream().mapToDouble(v -> ((Number) v).doubleValue()).toArray();
            out.add(new Seen(((Number) m.get("t")).doubleValue(), m.get("raw") == null ? null : point(m.get("raw")), point(m.get("out")),
                    TrackState.valueOf(((String) m.get("state")).toUpperCase(java.util.Locale.ROOT)), eye));
        }
        assertThat(out.size()).as("the whole run is in the trace").isLessThan(1000);
        return out;
    }

    private static PixelPoint point(Object list) {
        List<?> xy = (List<?>) list;
        return new PixelPoint(((Number) xy.get(0)).doubleValue(), ((Number) xy.get(1)).doubleValue());
    }
}
