package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Eye;

class EyeLocatorTest {
    private static final Box FACE = new Box(100, 50, 80, 80);
    private static final FaceCandidate PLAIN = new FaceCandidate(FACE, 1, null, null);
    private static final PixelPoint IMAGE_LEFT = new PixelPoint(120, 75), IMAGE_RIGHT = new PixelPoint(160, 77);
    private static final FaceCandidate WITH_EYES = new FaceCandidate(FACE, 1, IMAGE_LEFT, IMAGE_RIGHT);
    private final EyeLocator eyes = new EyeLocator();

    @Test
    void theSeedsHeuristicIsHalfWayAcrossAndAThirdDown() {
        CameraSettings s = CameraSettings.defaults().withRefineEyes(false);
        assertThat(eyes.locate(PLAIN, null, true, s)).isEqualTo(new PixelPoint(140, 50 + 0.3 * 80));
    }

    @Test
    void theScaleFactorShrinksTheEyeWindowAboutTheBoxCentre() {
        CameraSettings s = CameraSettings.defaults().withRefineEyes(false).withScaleFactor(0.5).withEyePosition(0, 0);
        assertThat(EyeLocator.eyeWindow(FACE, s)).isEqualTo(new Box(120, 70, 40, 40));
        assertThat(eyes.locate(PLAIN, null, true, s)).isEqualTo(new PixelPoint(120, 70));
    }

    @Test
    void oneEyeForAMonocularViewIsTheViewersOwnEye() {
        CameraSettings s = CameraSettings.defaults().withRefineEyes(false);
        // mirrored, the viewer's left eye is on the image's left; in the camera's own view it is on the right
        assertThat(eyes.locate(PLAIN, null, true, s.withEye(Eye.LEFT)).x()).isEqualTo(140 - 0.2 * 80);
        assertThat(eyes.locate(PLAIN, null, false, s.withEye(Eye.LEFT)).x()).isEqualTo(140 + 0.2 * 80);
        assertThat(eyes.locate(PLAIN, null, true, s.withEye(Eye.RIGHT)).x()).isEqualTo(140 + 0.2 * 80);
        assertThat(eyes.locate(PLAIN, null, false, s.withEye(Eye.RIGHT)).x()).isEqualTo(140 - 0.2 * 80);
    }

    @Test
    void refinedEyesUseTheDetectorsPupils() {
        CameraSettings s = CameraSettings.defaults().withRefineEyes(true);
        assertThat(eyes.locate(WITH_EYES, null, true, s)).isEqualTo(new PixelPoint(140, 76));
        assertThat(eyes.locate(WITH_EYES, null, true, s.withEye(Eye.LEFT))).isEqualTo(IMAGE_LEFT);
        assertThat(eyes.locate(WITH_EYES, null, false, s.withEye(Eye.LEFT))).isEqualTo(IMAGE_RIGHT);
        // without refinement the pupils are ignored
        assertThat(eyes.locate(WITH_EYES, null, true, s.withRefineEyes(false))).isEqualTo(new PixelPoint(140, 74));
    }

    @Test
    void theEyeCascadeFindsThePupilsOfTheReplayFace() {
        OpenCv.load();
        Replay replay = new Replay("still");
        org.opencv.core.Mat frame = org.opencv.imgcodecs.Imgcodecs.imread(replay.folder.resolve("0000.png").toString());
        org.opencv.core.Mat gray = FrameProcessor.prepare(frame, 0);
        FaceCandidate face = new CascadeFaceDetector(CameraSettings.Detector.HAAR, CameraSettings.TrackingMode.FIND_BIGGEST_OBJECT, 24)
                .detect(frame, gray).get(0);
        FaceCandidate found = eyes.findEyes(face, gray);
        assertThat(found.hasEyes()).isTrue();
        // the generator put the pupils 45 px apart at scale 1; this face is at scale 0.6
        assertThat(found.imageRightEye().x() - found.imageLeftEye().x()).isBetween(0.6 * 45 - 4, 0.6 * 45 + 4);
        assertThat(found.imageLeftEye().towards(found.imageRightEye(), 0.5).distance(replay.truth.get(0).eye())).isLessThan(3);
    }
}
