package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.videoio.VideoWriter;
import org.opencv.videoio.Videoio;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;

class FrameSourceTest {
    @TempDir Path tmp;

    @org.junit.jupiter.api.BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    @Test
    void aMissingCameraGivesTheClearMessageAndTheProgramGoesOn() {
        // index 97 exists on no test machine; V4L2 gives up at once
        assertThatThrownBy(() -> FrameSources.camera(CameraSettings.defaults().withCameraIndex(97)))
                .isInstanceOf(CameraUnavailableException.class)
                .hasMessage("No camera found at index 97; head tracking is off, the mouse moves the light");
        // and OpenCV is still usable afterwards
        Mat m = Mat.zeros(2, 2, CvType.CV_8UC1);
        assertThat(Core.countNonZero(m)).isZero();
    }

    @Test
    void aTrackerOnAMissingCameraStopsWithTheMessageAndCanBeRetried() throws Exception {
        HeadTracker tracker = HeadTracker.forCamera(CameraSettings.defaults().withCameraIndex(97));
        java.util.concurrent.ArrayBlockingQueue<String> stopped = new java.util.concurrent.ArrayBlockingQueue<>(2);
        tracker.addStopListener(reason -> stopped.add(String.valueOf(reason)));
        tracker.start();
        assertThat(stopped.poll(10, java.util.concurrent.TimeUnit.SECONDS))
                .isEqualTo("No camera found at index 97; head tracking is off, the mouse moves the light");
        assertThat(tracker.failure()).startsWith("No camera found at index 97");
        assertThat(tracker.latest().viewerX()).isZero(); // the viewer keeps its centred pose
        tracker.start(); // retry on request
        assertThat(stopped.poll(10, java.util.concurrent.TimeUnit.SECONDS)).startsWith("No camera found");
        tracker.stop();
    }

    @Test
    void imageSequenceReplaysInNameOrderWithTimestampsFromTheFrameRate() {
        Path still = new Replay("still").folder;
        try (ImageSequenceSource s = new ImageSequenceSource(still, 25, false)) {
            assertThat(s.frameCount()).isEqualTo(45);
            Frame first = s.next();
            Frame second = s.next();
            assertThat(first.index()).isZero();
            assertThat(second.timestampNanos()).isEqualTo(40_000_000L);
            assertThat(first.width()).isEqualTo(320);
            Mat expected = Imgcodecs.imread(still.resolve("0001.png").toString(), Imgcodecs.IMREAD_UNCHANGED);
            Mat diff = new Mat();
            Core.absdiff(expected, second.image(), diff);
            assertThat(Core.countNonZero(diff)).isZero();
            first.close();
            second.close();
        }
    }

    @Test
    void pacedReplayArrivesInRealTime() {
        Path still = new Replay("still").folder;
        try (ImageSequenceSource s = new ImageSequenceSource(still, 50, true)) {
            long start = System.nanoTime();
            for (int i = 0; i < 6; i++) s.next().close();
            assertThat((System.nanoTime() - start) / 1e6).isGreaterThanOrEqualTo(95); // 5 frame intervals of 20 ms
        }
    }

    /**
     * A reader that falls behind gets the newest frame that is due, as from a camera that overwrites its buffer, not
     * the frames it missed one by one (each staler than the last: the replay once ran seconds behind under load).
     */
    @Test
    void aLateReaderOfAPacedReplaySkipsToTheNewestDueFrame() {
        Path still = new Replay("still").folder;
        try (ImageSequenceSource s = new ImageSequenceSource(still, 50, true)) {
            long start = System.nanoTime();
            s.next().close();   // frame 0 starts the clock
            // the reader is busy for 110 ms (five intervals and a half): frames 1-5 are due by then
            while (System.nanoTime() - start < 110_000_000L) Thread.onSpinWait();
            long asked = System.nanoTime();
            try (Frame late = s.next()) {
                long elapsed = asked - start, index = late.index();
                assertThat(index).as("the newest frame due after %d ms", elapsed / 1_000_000).isGreaterThanOrEqualTo(5);
                // never a frame from the future: handed out at once, or waited for at its own time
                assertThat((System.nanoTime() - start) / 1e6).isGreaterThanOrEqualTo(index * 20.0 - 1);
            }
            try (Frame following = s.next()) {
                assertThat(following.index()).isGreaterThan(5);
            }
        }
    }

    /**
     * A looped replay keeps one clock across passes: a reader late at the loop's seam gets the pass's last frame, then
     * skips into the next pass as far as is due (a clock restarted each pass would add the lateness up, pass by pass).
     */
    @Test
    void aLoopedReplayIsPacedOnOneClockAcrossItsPasses() {
        Path still = new Replay("still").folder;   // 45 frames at 50 fps: a pass lasts 0.9 s
        try (LoopingSource s = FrameSources.loopedReplay(still, 50)) {
            s.next().close();
            // the replay's clock starts inside that first call, after the frame's decode (tens of ms cold or loaded);
            // counted from before the call, 1.1 s could still be frame 54 by the replay's own clock (a suite run failed so)
            long start = System.nanoTime();
            while (System.nanoTime() - start < 1_100_000_000L) Thread.onSpinWait();   // frame 55 (the next pass's 11th) is due
            try (Frame last = s.next()) {
                assertThat(last.index()).as("the first pass's last frame").isEqualTo(44);
            }
            try (Frame late = s.next()) {
                assertThat(late.index()).as("a frame of the second pass that is due by now").isGreaterThanOrEqualTo(55);
                assertThat(s.passes()).isEqualTo(2);
            }
        }
    }

    @Test
    void aBrokenTimestampFileIsNamedWithItsLine() throws Exception {
        Path dir = Files.createDirectory(tmp.resolve("broken"));
        Files.copy(new Replay("still").folder.resolve("0000.png"), dir.resolve("0000.png"));
        Files.copy(new Replay("still").folder.resolve("0001.png"), dir.resolve("0001.png"));
        Files.writeString(dir.resolve("timestamps.csv"), "frame,time_s\n0,0.0\n1,soon\n");
        assertThatThrownBy(() -> new ImageSequenceSource(dir, 30, false))
                .hasMessage(dir.resolve("timestamps.csv") + ":3: expected frame,time_s but found \"1,soon\"");
        Files.writeString(dir.resolve("timestamps.csv"), "frame,time_s\n0,0.0\n");
        assertThatThrownBy(() -> new ImageSequenceSource(dir, 30, false)).hasMessageContaining("lists 1 frames but the folder holds 2");
    }

    @Test
    void mjpegAviRoundTrips() {
        Path avi = tmp.resolve("session.avi");
        VideoWriter w = new VideoWriter(avi.toString(), Videoio.CAP_OPENCV_MJPEG, VideoWriter.fourcc('M', 'J', 'P', 'G'), 20,
                new Size(64, 48), true);
        assertThat(w.isOpened()).isTrue();
        for (int i = 0; i < 5; i++) {
            Mat m = new Mat(48, 64, CvType.CV_8UC3, new Scalar(40 * i, 100, 200));
            w.write(m);
            m.release();
        }
        w.release();
        try (FrameSource s = FrameSources.replay(avi, 30, false)) {
            assertThat(((FrameRate) s).fps()).isEqualTo(20.0);
            int n = 0;
            for (Frame f = s.next(); f != null; f = s.next(), n++) {
                assertThat(f.width()).isEqualTo(64);
                assertThat(f.timestampNanos()).isEqualTo(n * 50_000_000L);
                double blue = Core.mean(f.image()).val[0];
                assertThat(blue).isBetween(40.0 * n - 6, 40.0 * n + 6); // JPEG keeps flat colours within a few levels
                f.close();
            }
            assertThat(n).isEqualTo(5);
        }
    }

    @Test
    void mp4IsRefusedWithTheReason() throws Exception {
        Path mp4 = Files.writeString(tmp.resolve("clip.mp4"), "not really");
        assertThatThrownBy(() -> FrameSources.replay(mp4, 30, false))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("clip.mp4")
                .hasMessageContaining("cannot read mp4");
    }

    @Test
    void badReplayPathsNameTheProblem() throws Exception {
        assertThatThrownBy(() -> FrameSources.replay(tmp.resolve("nowhere.avi"), 30, false)).hasMessageContaining("no such video file or frame folder");
        Path empty = Files.createDirectory(tmp.resolve("empty"));
        assertThatThrownBy(() -> FrameSources.replay(empty, 30, false)).hasMessageContaining("holds no .png frames");
        Path junk = Files.writeString(tmp.resolve("junk.avi"), "junk");
        assertThatThrownBy(() -> FrameSources.replay(junk, 30, false)).hasMessageContaining("not an MJPEG .avi");
    }

    @Test
    void recorderWritesAReplayableSequenceAndNeverOverwrites() {
        Path dir = tmp.resolve("rec");
        try (FrameRecorder r = new FrameRecorder(dir)) {
            for (int i = 0; i < 3; i++) {
                try (Frame f = new Frame(new Mat(24, 32, CvType.CV_8UC3, new Scalar(i * 50, 0, 0)), i, 1_000_000_000L + i * 33_000_000L)) {
                    r.write(f);
                }
            }
        }
        assertThat(dir.resolve("timestamps.csv")).content().isEqualTo("frame,time_s\n0,0.0000\n1,0.0330\n2,0.0660\n");
        try (ImageSequenceSource s = new ImageSequenceSource(dir, 30, false)) {
            assertThat(s.frameCount()).isEqualTo(3);
            assertThat(s.fps()).isCloseTo(1 / 0.033, org.assertj.core.data.Offset.offset(1e-6)); // from the recorded times
            Frame f = s.next();
            assertThat(f.image().channels()).isEqualTo(3);
            f.close();
            s.next().close();
            Frame third = s.next();
            assertThat(third.timestampNanos()).isEqualTo(66_000_000L);
            third.close();
        }
        assertThatThrownBy(() -> new FrameRecorder(dir)).hasMessageContaining("already holds a recording");
    }
}
