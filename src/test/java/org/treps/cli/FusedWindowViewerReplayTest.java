package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraRig;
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
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSource;
import org.treps.track.FusedEvent;
import org.treps.track.ImageSequenceSource;
import org.treps.track.MultiTrackingRun;
import org.treps.track.WindowEye;
import org.treps.ui.TrackedView;

/**
 * The fused tracker of three cameras drives a real Java 3D viewer in the window projection across the wider arc:
 * where the visitor stands 55° to the left and to the right of the screen's normal (beyond the centre camera's field:
 * only a side camera sees them), the flat paint stays put and the raised square's top edge shows where the relief's
 * parallax puts it for the fused eye, as in {@link WindowViewerReplayTest} for one camera.
 */
class FusedWindowViewerReplayTest {
    private static final int W = 192, H = 128, SIDE = 48;
    /** A lower square than the one-camera test's: seen from 55° its top edge would otherwise leave the canvas. */
    private static final double DEPTH_PX = 0.04 * W;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
    }

    @Test void theFusedEyeDrivesTheWindowAcrossTheWideArc() throws Exception {
        Path folder = Path.of(getClass().getResource("/track/multicam_arc/truth.csv").toURI()).getParent();
        CameraRig rig = CameraSettingsFile.loadRig(folder.resolve("rig.properties"));
        CameraSettings s = CameraSettingsFile.load(folder.resolve("rig.properties"));
        List<FrameSource> sources = new ArrayList<>();
        for (int k = 0; k < 3; k++) sources.add(new ImageSequenceSource(folder.resolve("cam" + k), 30, false));
        List<FusedEvent> events = new ArrayList<>();
        try {
            MultiTrackingRun.track(sources, rig, s, null, Double.POSITIVE_INFINITY, events::add);
        } finally {
            sources.forEach(FrameSource::close);
        }
        double aspect = H / (double) W;
        // frames 28 and 181: the walk at -55° and +55° (make_multicam_replays.py)
        FusedEvent left = events.get(28), right = events.get(181);
        assertThat(left.cameras()).containsExactly(1);
        assertThat(right.cameras()).containsExactly(2);
        WindowEye.Point eyeL = left.inWindow(s.screenWidthM(), aspect), eyeR = right.inWindow(s.screenWidthM(), aspect);
        assertThat(eyeL.x()).as("left of the screen's edge").isLessThan(0);
        assertThat(eyeR.x()).as("right of the screen's edge").isGreaterThan(1);

        HeightMap heights = new HeightMap(W, H);
        int x0 = (W - SIDE) / 2, y0 = (H - SIDE) / 2;
        for (int y = y0; y < y0 + SIDE; y++) for (int x = x0; x < x0 + SIDE; x++) heights.set(x, y, 1f);
        RgbaImage colour = WindowViewerReplayTest.colour(x0, y0);
        RgbaImage[] seen = new RgbaImage[2];
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, NormalMap.flat(W, H),
                ReliefMaps.bake(heights, DEPTH_PX), Relief.NONE, Lighting.defaults(), notice -> {})) {
            int i = 0;
            for (FusedEvent e : new FusedEvent[] {left, right}) {
                ViewerOffset o = TrackedView.window(e, s.screenWidthM(), aspect);
                viewer.setViewerOffsetSource(() -> o, TrackedView.WINDOW);
                seen[i++] = WindowViewerReplayTest.rgba(viewer.renderCurrentView());
                assertThat(viewer.relief().eye()).as("the parallax eye is the fused one").isNotNull();
                assertThat(viewer.relief().eye().z()).isCloseTo(e.inWindow(s.screenWidthM(), aspect).z(), within(1e-9));
            }
        }
        for (int[] patch : new int[][] {{8, 8, 40, 40}, {W - 40, H - 40, W - 8, H - 8}})
            assertThat(WindowViewerReplayTest.bestShift(seen[0], seen[1], patch, 6)).as("flat paint at %d,%d", patch[0], patch[1]).containsExactly(0, 0);
        double t = DEPTH_PX / W;
        int mid = y0 + SIDE / 2;
        double[] fromLeft = WindowViewerReplayTest.redRun(seen[0], mid), fromRight = WindowViewerReplayTest.redRun(seen[1], mid);
        String measured = String.format(java.util.Locale.ROOT, "left eye %s red %s, right eye %s red %s", eyeL, java.util.Arrays.toString(fromLeft),
                eyeR, java.util.Arrays.toString(fromRight));
        // the side facing the eye is a wall seen at a grazing angle: its red begins between its base and its top edge
        assertThat(fromLeft[0]).as(measured).isBetween(x0 - 1.0, W * WindowViewerReplayTest.shown(x0 / (double) W, eyeL.x(), t, eyeL.z()) + 1);
        assertThat(fromLeft[1]).as(measured).isCloseTo(W * WindowViewerReplayTest.shown((x0 + SIDE) / (double) W, eyeL.x(), t, eyeL.z()), within(1.5));
        assertThat(fromRight[0]).as(measured).isCloseTo(W * WindowViewerReplayTest.shown(x0 / (double) W, eyeR.x(), t, eyeR.z()), within(1.5));
        assertThat(fromRight[1]).as(measured).isBetween(W * WindowViewerReplayTest.shown((x0 + SIDE) / (double) W, eyeR.x(), t, eyeR.z()) - 1, x0 + SIDE + 1.0);
    }
}
