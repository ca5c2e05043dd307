package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;

/**
 * The real tracker on real replay frames, with the source taken away in the ways a gallery's camera goes: its
 * files vanish (an unplugged camera's reads fail), its reads hang (a USB reset), a frame the detector chokes on.
 * Every wait is on a reported event; the latencies the kiosk promises are asserted on the event times.
 */
class SelfHealingTrackerTest {
    private static final double RETRY = 0.5, STALE = 1.0;
    @TempDir Path tmp;

    @BeforeAll static void loadOpenCv() {
        OpenCv.load();
    }

    /** What the healer reported, with when. */
    record Report(String kind, long nanos, String text, Throwable cause) {}

    static final class Reports implements SelfHealingTracker.Listener {
        final List<Report> all = new CopyOnWriteArrayList<>();

        @Override public void trackingOn(String source, double offSeconds) { all.add(new Report("on", System.nanoTime(), source, null)); }
        @Override public void trackingOff(String why) { all.add(new Report("off", System.nanoTime(), why, null)); }
        @Override public void error(String why, Throwable cause) { all.add(new Report("error", System.nanoTime(), why, cause)); }

        /** The first report of {@code kind} after the first {@code after} reports, waiting up to {@code seconds}. */
        Report await(String kind, int after, double seconds) throws InterruptedException {
            long end = System.nanoTime() + (long) (seconds * 1e9);
            while (System.nanoTime() < end) {
                for (int i = after; i < all.size(); i++) if (all.get(i).kind.equals(kind)) return all.get(i);
                Thread.sleep(5);
            }
            throw new AssertionError("no \"" + kind + "\" report within " + seconds + " s; reports: " + all);
        }
    }

    private static CameraSettings settings() {
        return Replay.settings(CameraSettings.Detector.HAAR);
    }

    private Path copyOf(String replay) throws IOException {
        Path to = tmp.resolve(replay);
        Files.createDirectories(to);
        try (Stream<Path> files = Files.list(new Replay(replay).folder)) {
            for (Path f : files.toList()) Files.copy(f, to.resolve(f.getFileName()));
        }
        return to;
    }

    private static void waitFor(BooleanSupplier condition, double seconds, String what) throws InterruptedException {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError("not within " + seconds + " s: " + what);
            Thread.sleep(5);
        }
    }

    @Test void framesThatVanishTurnTrackingOffAtOnceAndItResumesWhenTheyReturn() throws Exception {
        Path frames = copyOf("moving"), away = tmp.resolve("unplugged");
        Reports reports = new Reports();
        HeadTracker tracker = new HeadTracker(() -> new LoopingSource(() -> FrameSources.replay(frames, 30, true)), settings());
        try (SelfHealingTracker healer = new SelfHealingTracker(tracker, "replay", RETRY, STALE, reports)) {
            healer.start();
            reports.await("on", 0, 30);
            Files.move(frames, away);
            long gone = System.nanoTime();
            Report off = reports.await("off", 0, 10);
            assertThat((off.nanos() - gone) / 1e9).as("seconds until tracking is off").isLessThan(1.0);
            assertThat(off.text()).contains(frames.getFileName().toString());
            // it keeps trying, quietly: one "off", however many failed re-opens
            int before = healer.restarts();
            waitFor(() -> healer.restarts() >= before + 3, 30, "three more re-open attempts");
            assertThat(healer.health()).isEqualTo(SelfHealingTracker.Health.OFF);
            assertThat(reports.all.stream().filter(r -> r.kind().equals("off"))).hasSize(1);
            int seen = reports.all.size();
            Files.move(away, frames);
            long back = System.nanoTime();
            Report on = reports.await("on", seen, 30);
            assertThat((on.nanos() - back) / 1e9).as("seconds until tracking resumes").isLessThan(5.0);
            int index = tracker.latest().frameIndex();
            waitFor(() -> tracker.latest().frameIndex() > index + 5, 30, "frames flowing again");
            assertThat(reports.all).noneMatch(r -> r.kind().equals("error"));
        }
    }

    @Test void aReadThatHangsTurnsTrackingOffWithinTheStaleTimeAndAStuckOneIsAbandoned() throws Exception {
        Path frames = new Replay("moving").folder;
        AtomicInteger opened = new AtomicInteger();
        Object release = new Object();
        boolean[] released = {false};
        long[] lastFrame = {0};
        Reports reports = new Reports();
        // the first source delivers 10 frames and then hangs in next() for good, deaf to interrupts like a read
        // stuck in a camera driver; the sources opened after it work
        HeadTracker tracker = new HeadTracker(() -> {
            int n = opened.incrementAndGet();
            FrameSource real = new LoopingSource(() -> FrameSources.replay(frames, 30, true));
            return new FrameSource() {
                int delivered;

                @Override public Frame next() {
                    if (n == 1 && delivered == 10) {
                        synchronized (release) {
                            while (!released[0]) {
                                try {
                                    release.wait();
                                } catch (InterruptedException ignored) {
                                    // a stuck driver does not care
                                }
                            }
                        }
                        throw new CameraUnavailableException("released");
                    }
                    delivered++;
                    Frame f = real.next();
                    lastFrame[0] = System.nanoTime();
                    return f;
                }

                @Override public String description() { return "camera " + n; }

                @Override public void close() { real.close(); }
            };
        }, settings());
        try (SelfHealingTracker healer = new SelfHealingTracker(tracker, "camera", RETRY, STALE, reports)) {
            healer.start();
            reports.await("on", 0, 30);
            Report off = reports.await("off", 0, 30);
            double silent = (off.nanos() - lastFrame[0]) / 1e9;
            assertThat(silent).as("seconds from the last frame to tracking off").isBetween(STALE, STALE + 0.5);
            assertThat(off.text()).startsWith("no frame from camera for 1.");
            // abandoned after five stale periods, a fresh source is opened and tracking comes back by itself
            Report on = reports.await("on", 2, 30);
            assertThat((on.nanos() - off.nanos()) / 1e9).isBetween(3.5, 8.0);
            assertThat(opened.get()).isGreaterThanOrEqualTo(2);
        } finally {
            synchronized (release) {
                released[0] = true;
                release.notifyAll();
            }
        }
    }

    @Test void aDetectorErrorIsReportedAndTrackingRestarts() throws Exception {
        Path frames = copyOf("moving");
        // a 16-bit frame: OpenCV's histogram equalisation takes 8-bit images only, so the detector step throws
        Mat deep = new Mat(240, 320, CvType.CV_16UC3, new Scalar(30000, 30000, 30000));
        assertThat(Imgcodecs.imwrite(frames.resolve("0020.png").toString(), deep)).isTrue();
        deep.release();
        Reports reports = new Reports();
        HeadTracker tracker = new HeadTracker(() -> FrameSources.replay(frames, 30, true), settings());
        try (SelfHealingTracker healer = new SelfHealingTracker(tracker, "replay", RETRY, STALE, reports)) {
            healer.start();
            Report error = reports.await("error", 0, 30);
            assertThat(error.cause()).isNotNull().isNotInstanceOf(BadInputException.class);
            assertThat(error.text()).startsWith("head tracking stopped: ");
            // restarted: the replay plays from its first frame again
            int seen = reports.all.indexOf(error) + 1;
            reports.await("on", seen, 10);
            waitFor(() -> healer.restarts() >= 1 && tracker.latest().frameIndex() >= 0 && tracker.latest().frameIndex() < 20, 10,
                    "tracking again from the start");
        }
    }
}
