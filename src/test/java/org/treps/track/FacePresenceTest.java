package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/** The face mesh's presence score on real frames: a far visitor in a busy room, and the patches BlazeFace mistakes for faces. */
class FacePresenceTest {
    private static Mat frame(String replay, int index, String ext) {
        OpenCv.load();
        return Imgcodecs.imread(new Replay(replay).folder.resolve(String.format("%04d.%s", index, ext)).toString(), Imgcodecs.IMREAD_COLOR);
    }

    /** A box around the truth's eye point as BlazeFace draws it: the eyes at about 0.4 of a box one face width wide. */
    private static FaceCandidate atTruth(Replay.Truth t) {
        double w = t.faceWidth();
        return new FaceCandidate(new Box(t.eye().x() - w / 2, t.eye().y() - 0.4 * w, w, w), 0.6, null, null);
    }

    @Test
    void aFarVisitorInFrontOfTheLaunchTowersIsAFaceTheTowerTopIsNot() {
        Mat f = frame("busy_walk", 1, "jpg");
        try (FacePresence mesh = new FacePresence()) {
            assertThat(mesh.of(f, atTruth(new Replay("busy_walk").truth.get(1)))).as("the visitor").isGreaterThan(0.9);
            // the rocket's nose in the dark sky: BlazeFace scores it 0.5-0.7 for frames on end, as high as a far visitor
            assertThat(mesh.of(f, new FaceCandidate(new Box(151, 75, 34, 34), 0.62, null, null))).as("the tower top").isLessThan(0.5);
        }
        f.release();
    }

    @Test
    void aRolledHeadIsLevelledBeforeTheMeshLooks() {
        // frame 7 of the tilted replay: the head rolled by 35 degrees, as BlazeFace reports it (box and eyes)
        Mat f = frame("tilted", 7, "png");
        try (BlazeFaceDetector blazeFace = new BlazeFaceDetector(); FacePresence mesh = new FacePresence()) {
            FaceCandidate rolled = blazeFace.detect(f, f).get(0);
            double roll = Math.toDegrees(Math.atan2(rolled.imageRightEye().y() - rolled.imageLeftEye().y(),
                    rolled.imageRightEye().x() - rolled.imageLeftEye().x()));
            assertThat(Math.abs(roll)).as("roll degrees").isGreaterThan(30);
            assertThat(mesh.of(f, rolled)).isGreaterThan(0.5);
            // the same box seen unrolled: the mesh wants its faces level, which is why the crop turns
            FaceCandidate unrolled = new FaceCandidate(rolled.box(), rolled.confidence(), null, null);
            assertThat(mesh.of(f, unrolled)).isLessThan(mesh.of(f, rolled));
        }
        f.release();
    }
}
