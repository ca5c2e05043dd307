package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.CameraSettings;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;
import org.treps.web.Chromium;
import org.treps.web.WebExport;
import org.treps.web.WebScene;

/**
 * "Use camera" in Chromium with its fake camera fed a recorded replay (src/test/resources/track, converted to y4m):
 * the page's detector finds the face where the replay's ground truth has it, the eye follows the replay, and the
 * canvas behaves as a window (the flat ground stays put, the raised plateau shifts away from the eye); with no camera
 * the page says so in one line.
 */
class WebPageCameraTest {
    static final int W = 128, H = 128, SIDE = 48;
    static final double DEPTH = 16;
    /** Frames with a face the still test reads the distance over. */
    static final int STILL_FACES = 20;
    @TempDir Path dir;

    private Path page() { return page(dir); }

    /** The plateau page, exported into {@code dir}. */
    static Path page(Path dir) {
        Path page = dir.resolve("plateau");
        HeightMap plateau = ReliefScenes.plateau(W, H, SIDE);
        Lighting above = Lighting.defaults().withLight(Light.white(0.5, 0.5, 3)).withMaterial(0.4, 0.6, 0, 32);
        WebExport.write(page, new WebScene("plateau", ReliefScenes.noise(W, H, 21), ReliefScenes.normals(plateau, DEPTH),
                ReliefMaps.bake(plateau, DEPTH), Shading.PHONG, above, Relief.NONE));
        return page;
    }

    /** The replay's frames as a y4m file (4:2:0, grey: U = V = 128), as Chromium's fake camera plays it, looping. */
    private Path y4m(String replay) throws IOException { return y4m(replay, 0); }

    /** As {@link #y4m(String)}, from frame {@code from} on. */
    private Path y4m(String replay, int from) throws IOException { return y4m(dir, replay, from, 30); }

    /** The replay's frames from {@code from} on as a y4m file in {@code dir}, played at {@code fps} frames a second. */
    static Path y4m(Path dir, String replay, int from, int fps) throws IOException {
        Path folder = Path.of("src/test/resources/track", replay);
        List<Path> frames;
        try (var files = Files.list(folder)) { frames = files.filter(p -> p.toString().endsWith(".png")).sorted().skip(from).toList(); }
        BufferedImage first = ImageIO.read(frames.get(0).toFile());
        int w = first.getWidth(), h = first.getHeight();
        Path out = dir.resolve(replay + ".y4m");
        try (OutputStream o = Files.newOutputStream(out)) {
            o.write(("YUV4MPEG2 W" + w + " H" + h + " F" + fps + ":1 Ip A1:1 C420jpeg\n").getBytes(StandardCharsets.US_ASCII));
            byte[] chroma = new byte[2 * (w / 2) * (h / 2)];
            java.util.Arrays.fill(chroma, (byte) 128);
            for (Path f : frames) {
                BufferedImage img = ImageIO.read(f.toFile());
                byte[] y = new byte[w * h];
                for (int yy = 0; yy < h; yy++) for (int x = 0; x < w; x++) y[yy * w + x] = (byte) (img.getRaster().getSample(x, yy, 0));
                o.write("FRAME\n".getBytes(StandardCharsets.US_ASCII));
                o.write(y);
                o.write(chroma);
            }
        }
        return out;
    }

    /** The truth.csv rows with a face: eye_x, eye_y, face_w. */
    private static List<double[]> truth(String replay) throws IOException {
        List<double[]> rows = new ArrayList<>();
        List<String> lines = Files.readAllLines(Path.of("src/test/resources/track", replay, "truth.csv"));
        for (String line : lines.subList(1, lines.size())) {
            String[] v = line.split(",");
            if (v[2].equals("1")) rows.add(new double[] {Double.parseDouble(v[3]), Double.parseDouble(v[4]), Double.parseDouble(v[5])});
        }
        return rows;
    }

    static List<String> fakeCamera(Path y4m) {
        return List.of("--use-fake-device-for-media-stream", "--use-file-for-fake-video-capture=" + y4m, "--use-fake-ui-for-media-stream");
    }

    /** Clicks "Use camera", then takes {@code samples} readings, each the camera state and the frame drawn for it, one per new face. */
    private static List<Map<String, Object>> steps(int samples) {
        List<Map<String, Object>> s = new ArrayList<>();
        s.add(Chromium.step("evaluate", "expression", "document.getElementById('camera').click()"));
        for (int i = 0; i < samples; i++)
            s.add(Chromium.step("evaluate", "expression", "new Promise((resolve, reject) => { const t0 = performance.now(), n = window.treps.camera().faces;"
                    + " (function poll() { const c = window.treps.camera(); if (c.faces > n) resolve({ camera: c, frame: window.treps.pixels() });"
                    + " else if (performance.now() - t0 > 30000) reject(new Error('no new face in 30 s: ' + JSON.stringify(c))); else setTimeout(poll, 20); })(); })"));
        return s;
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> camera(Chromium.Page p, int i) { return (Map<String, Object>) ((Map<String, Object>) p.result(i).get("value")).get("camera"); }

    private static double[] numbers(Object list) { return ((List<?>) list).stream().mapToDouble(o -> ((Number) o).doubleValue()).toArray(); }

    @Test void aStillVisitorIsFoundWhereTheReplaysTruthHasThem() throws Exception {
        Chromium.assumeAvailable();
        // the replay's visitor steps in over its first frames (a face that never moves is a portrait to the tracker) and
        // then stands: the fake camera, which loops, plays the standing frames alone, else it would step in every loop
        List<double[]> all = truth("still");
        int from = settled(all);
        assertThat(from).as("the frame the visitor stands from").isLessThan(all.size() / 2);
        List<double[]> standing = all.subList(from, all.size());
        List<Map<String, Object>> steps = new ArrayList<>(steps(4));
        steps.add(Chromium.step("evaluate", "expression", "new Promise((resolve, reject) => { const t0 = performance.now();"
                + " (function poll() { const trace = window.treps.cameraTrace();"
                + "   if (trace.filter(f => f.face).length >= " + STILL_FACES + ") resolve(trace);"
                + "   else if (performance.now() - t0 > 30000) reject(new Error('not " + STILL_FACES + " faces in 30 s'));"
                + "   else setTimeout(poll, 20); })(); })"));
        Chromium.Page p = Chromium.open(page().resolve("index.html").toUri().toString(), W, H, steps, fakeCamera(y4m("still", from)), dir);
        assertThat(p.errors()).isEmpty();
        double[] mean = new double[3];
        for (double[] t : standing) for (int k = 0; k < 3; k++) mean[k] += t[k] / standing.size();
        double[] raw = new double[4], smoothed = new double[4];
        for (int i = 1; i <= 4; i++) {
            Map<String, Object> c = camera(p, i);
            double[] eye = numbers(c.get("eyePixel")), face = numbers(c.get("face")), smooth = numbers(c.get("smoothedPixel"));
            System.out.println("web camera still reading " + i + ": eye " + java.util.Arrays.toString(eye) + ", face " + java.util.Arrays.toString(face));
            // the kiosk's eye in the face box (CameraSettings eye x 0.5, y 0.3) against the true midpoint of the pupils
            assertThat(eye[0]).as("eye x, frame px").isCloseTo(mean[0], offset(4.0));
            // (9 px down: since the replay's visitor sways, one reading in some twenty came 8.0 px above the pupils)
            assertThat(eye[1]).as("eye y, frame px").isCloseTo(mean[1], offset(9.0));
            assertThat(smooth[0]).as("smoothed eye x, frame px").isCloseTo(mean[0], offset(4.0));
            assertThat(smooth[1]).as("smoothed eye y, frame px").isCloseTo(mean[1], offset(9.0));
            assertThat(face[2]).as("face width, frame px").isCloseTo(mean[2], offset(0.15 * mean[2]));
            raw[i - 1] = eye[0];
            smoothed[i - 1] = smooth[0];
        }
        System.out.println("web camera still: eye x as found " + java.util.Arrays.toString(raw) + ", smoothed " + java.util.Arrays.toString(smoothed));
        // the One Euro filter steadies a still head: its eye wanders no more than the detector's (give or take half a
        // pixel: the filter has also seen the frames between these readings)
        assertThat(spread(smoothed)).as("smoothed eye x range %s against the detector's %s", java.util.Arrays.toString(smoothed), java.util.Arrays.toString(raw))
                .isLessThanOrEqualTo(spread(raw) + 0.5);

        // the distance: as the desktop's estimator on the page's own measurements and clock, and steadier than measured
        List<WebPageDistances.Frame> distances = WebPageDistances.of(p.result(5).get("value"));
        WebPageDistances.assertAsTheDesktops(distances, (int) Math.round(numbers(camera(p, 4).get("rest"))[0] / CameraSettings.defaults().centreX()));
        double rawTravel = WebPageDistances.travel(distances, false), smoothTravel = WebPageDistances.travel(distances, true);
        System.out.printf("web camera still: distance over %d frames moved %.4f m in all as measured, %.4f m smoothed%n",
                distances.size(), rawTravel, smoothTravel);
        assertThat(smoothTravel).as("the smoothed distance's frame-to-frame travel against the measured one's").isLessThan(0.8 * rawTravel);
    }

    /** The first row from which every eye lies within 1 px of the last row's (the replay's every row has a face). */
    private static int settled(List<double[]> truth) {
        double[] end = truth.get(truth.size() - 1);
        int from = truth.size() - 1;
        while (from > 0 && Math.hypot(truth.get(from - 1)[0] - end[0], truth.get(from - 1)[1] - end[1]) < 1) from--;
        return from;
    }

    private static double spread(double[] a) {
        return java.util.Arrays.stream(a).max().orElseThrow() - java.util.Arrays.stream(a).min().orElseThrow();
    }

    @Test void theEyeFollowsAMovingVisitorAndTheCanvasIsAWindow() throws Exception {
        Chromium.assumeAvailable();
        Chromium.Page p = Chromium.open(page().resolve("index.html").toUri().toString(), W, H, steps(12), fakeCamera(y4m("moving")), dir);
        assertThat(p.errors()).isEmpty();
        List<double[]> truth = truth("moving");
        double lo = truth.stream().mapToDouble(t -> t[0]).min().orElseThrow(), hi = truth.stream().mapToDouble(t -> t[0]).max().orElseThrow();
        double seenLo = Double.MAX_VALUE, seenHi = -Double.MAX_VALUE;
        int left = -1, right = -1;
        double[] eyeLeft = null, eyeRight = null;
        for (int i = 1; i <= 12; i++) {
            Map<String, Object> c = camera(p, i);
            double x = numbers(c.get("eyePixel"))[0];
            // every reading lies on the replay's path: near some true eye position (the kiosk's eye in the face box sits some
            // 4 px above the true pupils on these faces, and a reading may fall between two frames of a 4-5 px/frame walk)
            double nearest = truth.stream().mapToDouble(t -> Math.hypot(t[0] - x, t[1] - numbers(c.get("eyePixel"))[1])).min().orElseThrow();
            assertThat(nearest).as("reading %d at %.1f px: distance to the truth's path", i, x).isLessThan(15);
            double[] eye = numbers(c.get("eye"));
            if (x < seenLo) { seenLo = x; left = i; eyeLeft = eye; }
            if (x > seenHi) { seenHi = x; right = i; eyeRight = eye; }
        }
        assertThat(seenHi - seenLo).as("the eye's sweep against the truth's " + lo + ".." + hi).isGreaterThan(0.4 * (hi - lo));
        // the camera's left is the visitor's right: the visitor furthest left in the frame stands furthest right of the screen
        assertThat(eyeLeft[0]).isGreaterThan(eyeRight[0]);
        RgbaImage a = imageOf(p, left), b = imageOf(p, right);
        // flat ground stays put; the plateau (raised by h) moves away from the eye by (p - e) h / (z - h)
        int[] ground = ReliefScenes.bestShift(a, b, 4, 4, 34, 34, 6);
        assertThat(ground).containsExactly(0, 0);
        int lo0 = (W - SIDE) / 2 + 6, hi0 = (W + SIDE) / 2 - 6;
        int[] moved = ReliefScenes.bestShift(a, b, lo0, lo0, hi0, hi0, 12);
        double hc = DEPTH / W;
        double expected = ((0.5 - eyeRight[0]) * hc / (eyeRight[2] - hc) - (0.5 - eyeLeft[0]) * hc / (eyeLeft[2] - hc)) * W;
        assertThat(Math.abs(expected)).as("the readings are far enough apart to see the shift").isGreaterThan(1.5);
        assertThat((double) moved[0]).as("plateau x shift between the two readings, px").isCloseTo(expected, offset(1.0));
    }

    private static RgbaImage imageOf(Chromium.Page p, int i) {
        @SuppressWarnings("unchecked") Map<String, Object> frame = (Map<String, Object>) ((Map<String, Object>) p.result(i).get("value")).get("frame");
        int w = ((Number) frame.get("width")).intValue(), h = ((Number) frame.get("height")).intValue();
        byte[] rgba = java.util.Base64.getDecoder().decode((String) frame.get("rgba"));
        int[] px = new int[w * h];
        for (int k = 0; k < px.length; k++) px[k] = 0xff000000 | (rgba[4 * k] & 0xff) << 16 | (rgba[4 * k + 1] & 0xff) << 8 | rgba[4 * k + 2] & 0xff;
        return new RgbaImage(w, h, px);
    }

    @Test void withoutACameraThePageSaysSoInOneLineAndKeepsThePointerLight() throws Exception {
        Chromium.assumeAvailable();
        Chromium.Page p = Chromium.open(page().resolve("index.html").toUri().toString(), W, H, List.of(
                Chromium.step("evaluate", "expression", "document.getElementById('camera').click()"),
                Chromium.step("evaluate", "expression", "new Promise(r => { const t0 = performance.now(); (function poll() { const s = document.getElementById('status').textContent;"
                        + " if (s.startsWith('no camera') || performance.now() - t0 > 20000) r(s); else setTimeout(poll, 20); })(); })"),
                Chromium.step("mouse", "x", 100, "y", 64), Chromium.step("view")), List.of(), dir);
        assertThat(p.errors()).isEmpty();
        String line = (String) p.result(1).get("value");
        assertThat(line).startsWith("no camera (").endsWith("the pointer still moves the light").doesNotContain("\n");
        assertThat((String) p.result(3).get("view")).as("the light under the pointer").startsWith("light=0.78").contains(",0.5,3&");
    }
}
