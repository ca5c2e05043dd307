package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.Viewers;
import org.treps.track.Frame;
import org.treps.track.FrameProcessor;
import org.treps.track.ImageSequenceSource;
import org.treps.track.TrackingEvent;
import org.treps.track.WindowEye;
import org.treps.ui.TrackedView;

/**
 * A real Java 3D viewer in the kiosk's window mode, driven by the walk-across replay through the same mapping as
 * the kiosk (tracker event -> WindowEye -> off-axis frustum and parallax eye). On the canvas: grey noise (flat
 * paint) with a raised red square. As the visitor crosses the room the flat paint stays put in the frame (a
 * window), and the raised square's top edge away from the visitor moves as the relief's parallax says a point at
 * height t seen from the eye E does: it shows at s = (P - E t / E_z) / (1 - t / E_z) in the canvas plane, while the
 * square's base on the side facing the visitor (its outline, at height 0) stays where it is.
 */
class WindowViewerReplayTest {
    private static final int W = 192, H = 128, SIDE = 48;
    /** The square stands a tenth of the canvas width. */
    private static final double DEPTH_PX = 0.1 * W;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
    }

    @Test void theRaisedPaintMovesAsTheParallaxSaysAndTheCanvasStaysPut() throws Exception {
        // a large screen so that a visitor 1-2 m away sees it from a wide angle: 1.2 m wide, camera above its centre
        CameraSettings s = CameraSettings.defaults().with(CameraSettings.SCREEN_WIDTH_M, 1.2);
        List<TrackingEvent> events = track("walk_across", s);
        double aspect = H / (double) W;
        // the visitor furthest left and right of the screen's centre once the tracker has settled on them
        List<TrackingEvent> settled = events.subList(15, events.size());
        java.util.Comparator<TrackingEvent> across = java.util.Comparator.comparingDouble(e -> WindowEye.of(e, s, aspect).x());
        TrackingEvent left = settled.stream().min(across).orElseThrow(), right = settled.stream().max(across).orElseThrow();
        WindowEye.Point eyeL = WindowEye.of(left, s, aspect), eyeR = WindowEye.of(right, s, aspect);
        assertThat(eyeL.x()).as("the visitor starts on the left of the screen").isLessThan(0.4);
        assertThat(eyeR.x()).as("and walks to the right").isGreaterThan(0.6);

        HeightMap heights = new HeightMap(W, H);
        int x0 = (W - SIDE) / 2, y0 = (H - SIDE) / 2;
        for (int y = y0; y < y0 + SIDE; y++) for (int x = x0; x < x0 + SIDE; x++) heights.set(x, y, 1f);
        RgbaImage colour = colour(x0, y0);
        RgbaImage[] seen = new RgbaImage[2];
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, NormalMap.flat(W, H),
                ReliefMaps.bake(heights, DEPTH_PX), Relief.NONE, Lighting.defaults(), notice -> {})) {
            int i = 0;
            for (TrackingEvent e : new TrackingEvent[] {left, right}) {
                ViewerOffset o = TrackedView.window(e, s, aspect);
                viewer.setViewerOffsetSource(() -> o, TrackedView.WINDOW);
                // the frame drawn with this offset's eye, however many frames the change takes to reach GL (on a
                // fresh machine the second frame after the change once still showed something else)
                seen[i++] = rgba(viewer.renderCurrentView());
                assertThat(viewer.relief().eye()).as("the parallax eye is the tracked one").isNotNull();
                assertThat(viewer.relief().eye().z()).isCloseTo(WindowEye.of(e, s, aspect).z(), within(1e-9));
            }
        }
        // the flat paint is where it was: the window does not move with the visitor
        for (int[] patch : new int[][] {{8, 8, 40, 40}, {W - 40, H - 40, W - 8, H - 8}})
            assertThat(bestShift(seen[0], seen[1], patch, 6)).as("flat paint at %d,%d", patch[0], patch[1]).containsExactly(0, 0);
        double t = DEPTH_PX / W;
        int mid = y0 + SIDE / 2;
        String measured = String.format(java.util.Locale.ROOT, "from the left (eye %.3f, %.3f) red %s predicted right %.1f; from the right (eye %.3f, %.3f) red %s predicted left %.1f",
                eyeL.x(), eyeL.z(), java.util.Arrays.toString(redRun(seen[0], mid)), W * shown((x0 + SIDE) / (double) W, eyeL.x(), t, eyeL.z()),
                eyeR.x(), eyeR.z(), java.util.Arrays.toString(redRun(seen[1], mid)), W * shown(x0 / (double) W, eyeR.x(), t, eyeR.z()));
        // seen from the left, the square's right top edge shows shifted right; its left side faces the eye: the base stays
        // (the wall facing the eye is seen at a grazing angle: its base lands within 2 px of the outline)
        assertThat(redRun(seen[0], mid)[0]).as(measured).isCloseTo(x0, within(2.5));
        assertThat(redRun(seen[0], mid)[1]).as(measured).isCloseTo(W * shown((x0 + SIDE) / (double) W, eyeL.x(), t, eyeL.z()), within(1.5));
        // from the right, the other way round
        assertThat(redRun(seen[1], mid)[0]).as(measured).isCloseTo(W * shown(x0 / (double) W, eyeR.x(), t, eyeR.z()), within(1.5));
        assertThat(redRun(seen[1], mid)[1]).as(measured).isCloseTo(x0 + SIDE, within(2.5));
    }

    /** Where a point at canvas x {@code p} and height t shows in the canvas plane from an eye at x {@code e}, distance z. */
    static double shown(double p, double e, double t, double z) {
        return (p - e * t / z) / (1 - t / z);
    }

    private static List<TrackingEvent> track(String replay, CameraSettings s) throws Exception {
        Path folder = Path.of(WindowViewerReplayTest.class.getResource("/track/" + replay + "/truth.csv").toURI()).getParent();
        List<TrackingEvent> out = new ArrayList<>();
        try (ImageSequenceSource source = new ImageSequenceSource(folder, 30, false); FrameProcessor p = new FrameProcessor(s)) {
            for (Frame f = source.next(); f != null; f = source.next()) {
                try (Frame frame = f) {
                    out.add(p.process(frame));
                }
            }
        }
        return out;
    }

    /** Seeded grey noise in 4x4 blocks, the square red. */
    static RgbaImage colour(int x0, int y0) {
        Random r = new Random(11);
        int[] px = new int[W * H];
        int[] blocks = new int[(W / 4) * (H / 4)];
        for (int i = 0; i < blocks.length; i++) blocks[i] = 60 + r.nextInt(140);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                boolean red = x >= x0 && x < x0 + SIDE && y >= y0 && y < y0 + SIDE;
                int g = blocks[(y / 4) * (W / 4) + x / 4];
                px[y * W + x] = red ? 0xffe02020 : 0xff000000 | g << 16 | g << 8 | g;
            }
        return new RgbaImage(W, H, px);
    }

    static RgbaImage rgba(BufferedImage img) {
        int[] px = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
        return new RgbaImage(img.getWidth(), img.getHeight(), px);
    }

    /** The first and one past the last red column of row y (red clearly above green and blue). */
    static double[] redRun(RgbaImage img, int y) {
        int first = -1, last = -1;
        for (int x = 0; x < img.width(); x++) {
            int c = img.argb(x, y), rr = c >> 16 & 0xff, gg = c >> 8 & 0xff, bb = c & 0xff;
            if (rr > gg + 60 && rr > bb + 60) {
                if (first < 0) first = x;
                last = x;
            }
        }
        return new double[] {first, last + 1};
    }

    /** The shift within ±reach px that best matches the patch of {@code a} in {@code b} (sum of squared differences). */
    static int[] bestShift(RgbaImage a, RgbaImage b, int[] patch, int reach) {
        double best = Double.MAX_VALUE;
        int[] shift = {0, 0};
        for (int dy = -reach; dy <= reach; dy++)
            for (int dx = -reach; dx <= reach; dx++) {
                double sum = 0;
                for (int y = patch[1]; y < patch[3]; y++)
                    for (int x = patch[0]; x < patch[2]; x++) {
                        int ax = x + dx, ay = y + dy;
                        if (ax < 0 || ay < 0 || ax >= b.width() || ay >= b.height()) { sum += 1e6; continue; }
                        double d = (a.argb(x, y) & 0xff) - (b.argb(ax, ay) & 0xff);
                        sum += d * d;
                    }
                if (sum < best) { best = sum; shift = new int[] {dx, dy}; }
            }
        return shift;
    }
}
