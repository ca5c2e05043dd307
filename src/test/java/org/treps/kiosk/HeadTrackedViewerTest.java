package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.treps.cli.Main;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jogamp.java3d.Transform3D;
import org.jogamp.vecmath.Matrix3d;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.YAxis;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.Viewers;
import org.treps.track.HeadTracker;
import org.treps.track.TrackState;
import org.treps.track.TrackingEvent;

/**
 * A recorded replay through the real head tracker into a real Java 3D viewer (off-screen Canvas3D; run under
 * xvfb-run): the canvas turns with the viewer coordinates, and back to the centre when the face is lost.
 */
class HeadTrackedViewerTest {
    private static final double TILT = 20;
    private static final int W = 48, H = 32;
    @TempDir Path dir;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
    }

    /** One poll of the viewer: the event it was handed and the canvas's turn about y (yaw) and x (pitch), in degrees. */
    record Sample(TrackingEvent event, double yaw, double pitch, ViewerOffset applied) {}

    /** Truth rows of a replay: frame, time, present, eye x, eye y, face width (unmirrored frame pixels). */
    private static List<double[]> truth(Path folder) throws IOException {
        List<String> lines = Files.readAllLines(folder.resolve("truth.csv"));
        List<double[]> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size()))
            rows.add(java.util.Arrays.stream(line.split(",")).mapToDouble(Double::parseDouble).toArray());
        return rows;
    }

    private static Path replay(String name) throws URISyntaxException {
        return Path.of(HeadTrackedViewerTest.class.getResource("/track/" + name + "/truth.csv").toURI()).getParent();
    }

    /** Runs the whole replay, paced like a camera, polling the viewer frame by frame as Java 3D would. */
    private static List<Sample> follow(Path folder, double fps, CameraSettings settings) throws InterruptedException {
        List<Sample> samples = new ArrayList<>();
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), filled(0xff808080),
                NormalMap.flat(W, H), Lighting.defaults());
             TrackedViewerOffset head = new TrackedViewerOffset(HeadTracker.forReplay(folder, fps, settings))) {
            viewer.setViewerOffsetSource(head, new HeadCoupling(TILT, false));
            List<String> late = new ArrayList<>();
            assertThat(head.start(10, late::add)).isNull();
            long deadline = System.nanoTime() + 60_000_000_000L;
            while (head.tracker().isRunning() && System.nanoTime() < deadline) {
                viewer.renderOffScreen();
                TrackingEvent e = (TrackingEvent) head.lastHandedOut();
                double[] angles = yawPitch(viewer.canvasTransform());
                samples.add(new Sample(e, angles[0], angles[1], viewer.appliedOffset()));
                Thread.sleep(5);
            }
            assertThat(head.tracker().failureCause()).isNull();
            assertThat(late).isEmpty();
        }
        return samples;
    }

    /** The canvas transform is Ry(yaw) * Rx(pitch); read both back from the rotation matrix. */
    private static double[] yawPitch(Transform3D t) {
        Matrix3d m = new Matrix3d();
        t.get(m);
        return new double[] {Math.toDegrees(Math.atan2(-m.m20, m.m00)), Math.toDegrees(Math.atan2(-m.m12, m.m11))};
    }

    @Test void theCanvasTurnsWithTheTrackedHead() throws Exception {
        Path folder = replay("moving");
        List<double[]> truth = truth(folder);
        // BlazeFace finds this head at every size (LBP misses it below 45 px; see docs/head-tracking.md)
        CameraSettings settings = CameraSettings.defaults().withTrackingSize(24).withDetector(CameraSettings.Detector.BLAZEFACE);
        List<Sample> samples = follow(folder, 30, settings);
        List<Sample> tracked = samples.stream().filter(s -> s.event().frameIndex() >= 0).toList();
        assertThat(tracked.stream().mapToInt(s -> s.event().frameIndex()).distinct().count()).isGreaterThan(20);
        int left = 0, right = 0, compared = 0;
        double error = 0;
        for (Sample s : tracked) {
            TrackingEvent e = s.event();
            // the pose is exactly the one the coupling asks for: viewer to the right turns the canvas to the left (negative yaw);
            // the tracker's y is upwards, the viewer's downwards, and a viewer lower down tilts the canvas to face upwards
            assertThat(s.yaw()).isCloseTo(-e.viewerX() * TILT, offset(1e-6));
            assertThat(s.pitch()).isCloseTo(e.viewerY() * TILT, offset(1e-6));
            assertThat(s.applied().x()).isEqualTo(e.viewerX());
            // ...and the viewer coordinates follow the head: mirrored, the camera's right is the viewer's left (after the
            // first few frames, while the tracker glides in from the centre to the face it has just found; a frame where
            // the detector missed the face holds the last pose, which is the tracker's business, not the viewer's)
            if (e.frameIndex() < 10 || !e.detected()) continue;
            double[] row = truth.get(e.frameIndex());
            double expectedX = ((e.frameWidth() - row[3]) / e.frameWidth() - 0.5) / 0.5;
            // the One Euro filter lags a head moving this fast (9 px a frame) by a few frames: allow that at worst
            assertThat(e.viewerX()).as("frame %d", e.frameIndex()).isCloseTo(expectedX, offset(0.3));
            error += Math.abs(e.viewerX() - expectedX);
            compared++;
            if (expectedX < -0.25) {
                assertThat(s.yaw()).isPositive();
                left++;
            } else if (expectedX > 0.25) {
                assertThat(s.yaw()).isNegative();
                right++;
            }
        }
        assertThat(compared).as("samples of detected faces").isGreaterThan(15);
        assertThat(error / compared).as("mean viewer x error").isLessThan(0.15);
        assertThat(left).as("samples with the head well to the left").isGreaterThan(3);
        assertThat(right).as("samples with the head well to the right").isGreaterThan(3);
    }

    @Test void withTheFaceLostTheCanvasEasesBackToTheCentre() throws Exception {
        Path folder = replay("loss");   // face at x 110 (frames 0-14), gone (15-39), back at x 210 (40-49), 10 fps
        CameraSettings settings = CameraSettings.defaults().withTrackingSize(24).withDetector(CameraSettings.Detector.LBP)
                .withLossTiming(0.3, 0.5);
        List<Sample> samples = follow(folder, 10, settings);
        // before the loss: mirrored, the face is right of centre, so the canvas turns left
        List<Sample> before = samples.stream().filter(s -> s.event().frameIndex() >= 8 && s.event().frameIndex() <= 14).toList();
        assertThat(before).isNotEmpty().allSatisfy(s -> assertThat(s.yaw()).isLessThan(-3));
        // held, then eased: the turn only shrinks, and long after the loss the canvas faces straight ahead
        List<Sample> lost = samples.stream().filter(s -> s.event().frameIndex() >= 15 && s.event().frameIndex() <= 39).toList();
        for (int i = 1; i < lost.size(); i++)
            assertThat(Math.abs(lost.get(i).yaw())).isLessThanOrEqualTo(Math.abs(lost.get(i - 1).yaw()) + 1e-9);
        List<Sample> centred = lost.stream().filter(s -> s.event().frameIndex() >= 25).toList();
        assertThat(centred).isNotEmpty().allSatisfy(s -> {
            assertThat(s.event().state()).isEqualTo(TrackState.CENTRED);
            assertThat(s.yaw()).isCloseTo(0, offset(1e-6));
            assertThat(s.pitch()).isCloseTo(0, offset(1e-6));
        });
        // found again on the other side: the canvas turns the other way
        Sample last = samples.get(samples.size() - 1);
        assertThat(last.event().frameIndex()).isGreaterThanOrEqualTo(45);
        assertThat(last.yaw()).isGreaterThan(3);
    }

    @Test void viewAndKioskWithoutTheCameraSayWhyAndKeepRunning() throws Exception {
        Path colour = dir.resolve("c.png"), normal = dir.resolve("n.png");
        ImageFiles.writePng(filled(0xff806040), colour);
        NormalMapFiles.write(NormalMap.flat(W, H), normal, YAxis.UP);
        Path settings = dir.resolve("none.properties");   // absent: the defaults, whatever the user's own file says
        String[] view = run("view", "--colour", colour.toString(), "--normal", normal.toString(), "--camera", "97",
                "--settings", settings.toString(), "--exit-after", "1.5");
        assertThat(view[0]).isEqualTo("0");
        assertThat(view[1]).contains("treps: No camera found at index 97; head tracking is off, the mouse moves the light");
        assertThat(Double.parseDouble(view[2])).as("seconds it kept running").isGreaterThanOrEqualTo(1.5);
        String[] kiosk = run("kiosk", "--colour", colour.toString(), "--normal", normal.toString(), "--camera", "97",
                "--settings", settings.toString(), "--exit-after", "1.5");
        assertThat(kiosk[0]).as(kiosk[1]).isEqualTo("0");
        assertThat(kiosk[1]).contains("treps: No camera found at index 97; head tracking is off, the light sweeps slowly by itself.");
        assertThat(Double.parseDouble(kiosk[2])).isGreaterThanOrEqualTo(1.5);
    }

    private static RgbaImage filled(int argb) {
        int[] px = new int[W * H];
        java.util.Arrays.fill(px, argb);
        return new RgbaImage(W, H, px);
    }

    /** Exit code, standard error and wall seconds of one CLI run. */
    private static String[] run(String... args) {
        PrintStream saved = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        long start = System.nanoTime();
        int code;
        try {
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            code = Main.run(args);
        } finally {
            System.setErr(saved);
        }
        return new String[] {Integer.toString(code), err.toString(StandardCharsets.UTF_8), Double.toString((System.nanoTime() - start) / 1e9)};
    }
}
