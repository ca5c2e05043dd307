package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Set;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.Viewers;
import org.treps.track.FrameSources;
import org.treps.track.HeadTracker;
import org.treps.track.LoopingSource;

/**
 * The kiosk's wiring on a real off-screen Java 3D viewer and the real tracker on a looped replay whose frames are
 * taken away mid-run and given back: the head drives the view, then the light sweeps while the viewer goes on
 * rendering, then the head drives it again. The test renders frame after frame as Java 3D would, and every wait is
 * on what the viewer or the session reports.
 */
class KioskSessionTest {
    private static final int W = 48, H = 32;
    @TempDir Path dir;

    /** Renders frames until {@code condition} holds; returns the seconds it took. */
    private static double renderUntil(CanvasViewer viewer, BooleanSupplier condition, double seconds, String what) {
        long start = System.nanoTime(), end = start + (long) (seconds * 1e9);
        while (!condition.getAsBoolean()) {
            assertThat(viewer.renderOffScreen()).isNotNull();
            if (System.nanoTime() > end) throw new AssertionError("not within " + seconds + " s: " + what);
        }
        return (System.nanoTime() - start) / 1e9;
    }

    @Test void theLightSweepsWhileTheFramesAreGoneAndTheHeadTakesOverAgainWhenTheyReturn() throws Exception {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        Path frames = Files.createDirectories(dir.resolve("frames")), away = dir.resolve("unplugged");
        try (Stream<Path> files = Files.list(Path.of("src/test/resources/track/moving"))) {
            for (Path f : files.toList()) Files.copy(f, frames.resolve(f.getFileName()));
        }
        int[] px = new int[W * H];
        java.util.Arrays.fill(px, 0xff808080);
        CameraSettings settings = CameraSettings.defaults().withTrackingSize(24).withDetector(CameraSettings.Detector.BLAZEFACE);
        StringWriter err = new StringWriter();
        KioskStatus status = new KioskStatus(dir.resolve("status.json"), "replay", false);
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), new RgbaImage(W, H, px), NormalMap.flat(W, H),
                Lighting.defaults());
             TrackedViewerOffset head = new TrackedViewerOffset(new HeadTracker(
                     () -> new LoopingSource(() -> FrameSources.replay(frames, 30, true)), settings));
             KioskLog log = KioskLog.open(dir.resolve("kiosk.log"), new PrintWriter(err));
             KioskSession session = new KioskSession(viewer, new HeadCoupling(20, false), head, "replay", 0.5, 4, log, status, 1000)) {
            Light placed = viewer.lighting().light();
            assertThat(session.start(30)).as("no notice: tracking from the start").isNull();

            // tracked: the head turns the canvas, the light stays where it was put
            renderUntil(viewer, () -> !viewer.appliedOffset().equals(ViewerOffset.CENTRE), 30, "the head moves the view");
            assertThat(viewer.lighting().light().x()).isEqualTo(placed.x());
            assertThat(viewer.lighting().light().y()).isEqualTo(placed.y());

            // the frames go: within a second the view recentres and the light starts sweeping, and rendering goes on
            Files.move(frames, away);
            double off = renderUntil(viewer, () -> !status.tracking(), 10, "tracking off");
            assertThat(off).as("seconds until the sweep").isLessThan(1.0);
            Set<Double> sweptTo = new HashSet<>();
            renderUntil(viewer, () -> {
                sweptTo.add(viewer.lighting().light().x());
                return sweptTo.size() >= 10;
            }, 10, "the light at ten places");
            assertThat(viewer.appliedOffset()).isEqualTo(ViewerOffset.CENTRE);
            assertThat(status.tracking()).isFalse();

            // ...and back: within 5 s the head drives the view again and the sweep has stopped where the light was put
            Files.move(away, frames);
            double on = renderUntil(viewer, status::tracking, 10, "tracking on");
            assertThat(on).as("seconds until tracking resumes").isLessThan(5.0);
            renderUntil(viewer, () -> !viewer.appliedOffset().equals(ViewerOffset.CENTRE), 30, "the head moves the view again");
            assertThat(viewer.lighting().light().x()).isEqualTo(placed.x());
            assertThat(session.healer().restarts()).isGreaterThanOrEqualTo(1);
        }
        assertThat(Files.readString(dir.resolve("kiosk.log")))
                .contains("head tracking is on: frames from replay\n")
                .contains("head tracking is off, the light sweeps slowly by itself.")
                .contains("head tracking is on: frames from replay again after");
        assertThat(Files.readString(dir.resolve("status.json"))).contains("\"state\": \"stopped\"");
    }
}
