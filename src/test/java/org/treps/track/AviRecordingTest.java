package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.treps.io.AtomicFiles;
import org.treps.model.CameraSettings.Detector;

/** {@code treps record --format avi}: replay frames written as MJPEG through VideoWriter come back through the .avi source. */
class AviRecordingTest {
    @TempDir Path tmp;

    @Test void anAviOfReplayFramesReadsBackFrameForFrameAndTracksLikeTheFrames() throws Exception {
        Replay replay = new Replay("moving");
        Path avi = tmp.resolve("moving.avi");
        List<Mat> originals = new ArrayList<>();
        // as treps record writes it: into a temp file (a .part name, not .avi) that is then moved into place
        AtomicFiles.write(avi, temp -> {
            try (ImageSequenceSource frames = new ImageSequenceSource(replay.folder, replay.fps, false);
                 AviRecorder recorder = new AviRecorder(temp, replay.fps, 95)) {
                for (Frame f = frames.next(); f != null; f = frames.next()) {
                    try (Frame frame = f) {
                        recorder.write(frame);
                        originals.add(grey(frame.image()));
                    }
                }
                assertThat(recorder.frameCount()).isEqualTo(replay.truth.size());
            }
        });
        try (var left = java.nio.file.Files.list(tmp)) {
            assertThat(left.map(p -> p.getFileName().toString())).containsExactly("moving.avi");
        }
        try (VideoFileSource video = new VideoFileSource(avi, 1, false)) {
            assertThat(video.fps()).isCloseTo(replay.fps, offset(0.05));   // the AVI header rounds the rate
            int i = 0;
            for (Frame f = video.next(); f != null; f = video.next(), i++) {
                try (Frame frame = f) {
                    assertThat(frame.index()).isEqualTo(i);
                    assertThat(frame.timestampNanos()).isEqualTo(Math.round(i * 1e9 / video.fps()));
                    Mat back = grey(frame.image()), diff = new Mat();
                    assertThat(back.size()).isEqualTo(originals.get(i).size());
                    Core.absdiff(back, originals.get(i), diff);
                    // JPEG at quality 95: a grey level or two on average
                    assertThat(Core.mean(diff).val[0]).as("frame %d mean difference", i).isLessThan(2.0);
                    back.release();
                    diff.release();
                }
            }
            assertThat(i).isEqualTo(originals.size());
        }
        originals.forEach(Mat::release);
        // and the tracker finds the head in the video as it does in the frames
        var settings = Replay.settings(Detector.BLAZEFACE);
        List<TrackingEvent> fromFrames = replay.run(settings).stream().map(Replay.Step::event).toList();
        List<TrackingEvent> fromVideo = new ArrayList<>();
        try (VideoFileSource video = new VideoFileSource(avi, replay.fps, false)) {
            TrackingRun.track(video, settings, null, Double.POSITIVE_INFINITY, fromVideo::add);
        }
        assertThat(fromVideo).hasSameSizeAs(fromFrames);
        for (int i = 0; i < fromFrames.size(); i++) {
            assertThat(fromVideo.get(i).detected()).isEqualTo(fromFrames.get(i).detected());
            if (fromFrames.get(i).detected())
                assertThat(fromVideo.get(i).eye().distance(fromFrames.get(i).eye())).as("frame %d eye", i).isLessThan(2.0);
        }
    }

    private static Mat grey(Mat image) {
        Mat g = new Mat();
        if (image.channels() == 1) image.copyTo(g);
        else Imgproc.cvtColor(image, g, Imgproc.COLOR_BGR2GRAY);
        return g;
    }
}
