package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;

/** Smoothing, jump rejection and loss handling, end to end on the replays. */
class ReplayBehaviourTest {

    @ParameterizedTest(name = "{0}, refined eyes {1}")
    @CsvSource({"HAAR, false", "HAAR, true", "HAAR_ALT2, false", "LBP, false", "BLAZEFACE, true"})
    void stillHeadGivesAStillPoint(Detector detector, boolean refine) {
        Replay replay = new Replay("still");
        List<Replay.Step> steps = replay.run(Replay.settings(detector).withRefineEyes(refine));
        // tracking starts with a 0.5 s glide from the centre to the face; judge the 0.8 s after it has settled
        List<Replay.Step> settled = steps.subList(20, steps.size());
        assertThat(settled).allMatch(s -> s.event().detected());
        assertThat(rms(settled, true)).as("smoothed jitter, px RMS").isLessThan(1.0);
        // and the filter is what makes it still: the raw points shake more
        assertThat(rms(settled, false)).as("raw jitter, px RMS").isGreaterThan(rms(settled, true));
    }

    @ParameterizedTest
    @EnumSource(value = Detector.class, names = {"HAAR", "BLAZEFACE"})
    void oneFrameBackgroundFaceDoesNotStealTheTrack(Detector detector) {
        Replay replay = new Replay("false_positive");
        CameraSettings settings = Replay.settings(detector);
        // the poster face is really detected in frame 15, and it is the largest there
        List<FaceCandidate> faces;
        try (FaceDetector faceDetector = FrameProcessor.createDetector(settings)) {
            Mat frame = Imgcodecs.imread(replay.folder.resolve("0015.png").toString());
            Mat gray = FrameProcessor.prepare(frame, 0);
            faces = faceDetector.detect(frame, gray);
        }
        double tracked = replay.truth.get(15).faceWidth();
        assertThat(faces).anyMatch(f -> f.box().width() > 1.6 * tracked);

        List<Replay.Step> steps = replay.run(settings);
        PixelPoint before = steps.get(14).event().eye();
        for (Replay.Step s : steps.subList(15, 22)) {
            assertThat(s.event().eye().distance(before)).as("frame %d", s.truth().frame()).isLessThan(2.0);
            assertThat(s.event().face().width()).isLessThan(1.3 * tracked);
        }
    }

    @Test
    void lostFaceHoldsThenEasesToTheCentreThenRecoversWithoutAJump() {
        Replay replay = new Replay("loss"); // 10 fps: face in 0-14, gone in 15-39, elsewhere in 40-49
        CameraSettings settings = Replay.settings(Detector.HAAR).withLossTiming(1.0, 1.0);
        List<Replay.Step> steps = replay.run(settings);
        PixelPoint last = steps.get(14).event().eye();
        PixelPoint centre = new PixelPoint(160, 120);
        assertThat(steps.get(14).event().state()).isEqualTo(TrackState.TRACKING);
        for (int i = 15; i <= 24; i++) { // lost at 1.5 s; held until 2.5 s
            assertThat(steps.get(i).event().state()).isEqualTo(TrackState.HOLDING);
            assertThat(steps.get(i).event().eye().distance(last)).isLessThan(1e-9);
        }
        // easing: each frame closer to the centre, never overshooting
        for (int i = 26; i <= 34; i++) {
            assertThat(steps.get(i).event().state()).isEqualTo(TrackState.EASING);
            assertThat(steps.get(i).event().eye().distance(centre)).isLessThan(steps.get(i - 1).event().eye().distance(centre));
        }
        for (int i = 35; i <= 39; i++) {
            assertThat(steps.get(i).event().state()).isEqualTo(TrackState.CENTRED);
            assertThat(steps.get(i).event().eye().distance(centre)).isLessThan(1e-9);
            assertThat(steps.get(i).event().viewerX()).isEqualTo(0.0);
        }
        // found again 50 px away: no frame moves more than a third of the way, and it arrives within 0.6 s
        PixelPoint target = steps.get(49).event().rawEye();
        double distance = centre.distance(target);
        assertThat(distance).isGreaterThan(40);
        assertThat(steps.get(40).event().eye().distance(centre)).isLessThan(1e-9);
        for (int i = 41; i <= 46; i++)
            assertThat(steps.get(i).event().eye().distance(steps.get(i - 1).event().eye())).isLessThan(distance / 3);
        assertThat(steps.get(46).event().state()).isEqualTo(TrackState.TRACKING);
        assertThat(steps.get(46).event().eye().distance(target)).isLessThan(3);
    }

    @Test
    void viewerCoordinatesFollowTheMirroredHead() {
        Replay replay = new Replay("moving");
        List<Replay.Step> plain = replay.run(Replay.settings(Detector.HAAR));
        List<Replay.Step> mirrored = replay.run(Replay.settings(Detector.HAAR).withMirror(true));
        for (int i = 5; i < plain.size(); i++) {
            TrackingEvent p = plain.get(i).event(), m = mirrored.get(i).event();
            // in camera orientation a head on the image's right is the viewer's left: viewer x is negative
            double expected = -(p.eye().x() / 320 - 0.5) / 0.5;
            assertThat(p.viewerX()).isCloseTo(expected, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(p.viewerY()).isCloseTo((0.5 - p.eye().y() / 240) / 0.5, org.assertj.core.data.Offset.offset(1e-9));
            // mirroring flips the pixels, not the meaning
            assertThat(m.mirrored()).isTrue();
            assertThat(m.viewerX()).isCloseTo(p.viewerX(), org.assertj.core.data.Offset.offset(0.03));
            assertThat(m.yawDegrees()).isCloseTo(m.viewerX() * 30, org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    private static double rms(List<Replay.Step> steps, boolean smoothed) {
        double mx = 0, my = 0;
        for (Replay.Step s : steps) {
            PixelPoint p = smoothed ? s.event().eye() : s.event().rawEye();
            mx += p.x() / steps.size();
            my += p.y() / steps.size();
        }
        double sum = 0;
        for (Replay.Step s : steps) {
            PixelPoint p = smoothed ? s.event().eye() : s.event().rawEye();
            sum += (p.x() - mx) * (p.x() - mx) + (p.y() - my) * (p.y() - my);
        }
        return Math.sqrt(sum / steps.size());
    }
}
