package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

class FacePickerTest {
    private static FaceCandidate face(double x, double y, double size) {
        return new FaceCandidate(new Box(x, y, size, size), 0.9, null, null);
    }

    @Test
    void withoutATrackTheLargestFaceWins() {
        FacePicker p = new FacePicker(1);
        FaceCandidate big = face(200, 50, 80);
        assertThat(p.pick(List.of(face(10, 10, 40), big, face(100, 100, 60)), 0)).isSameAs(big);
    }

    @Test
    void aSuddenLargeFaceElsewhereIsIgnoredWhileTheTrackedOneIsSeen() {
        FacePicker p = new FacePicker(1);
        FaceCandidate viewer = face(50, 60, 50);
        p.pick(List.of(viewer), 0);
        FaceCandidate viewerAgain = face(52, 61, 51);
        assertThat(p.pick(List.of(viewerAgain, face(180, 20, 120)), 1 / 30.0)).isSameAs(viewerAgain);
    }

    @Test
    void anImplausibleFaceAloneTakesOverOnlyAfterSeveralFrames() {
        FacePicker p = new FacePicker(1);
        p.pick(List.of(face(50, 60, 50)), 0);
        FaceCandidate other = face(200, 40, 100);
        for (int i = 1; i < FacePicker.FRAMES_TO_SWITCH; i++)
            assertThat(p.pick(List.of(other), i / 30.0)).isNull();
        assertThat(p.pick(List.of(other), FacePicker.FRAMES_TO_SWITCH / 30.0)).isSameAs(other);
        // and from then on it is the track
        FaceCandidate near = face(202, 41, 98);
        assertThat(p.pick(List.of(near, face(50, 60, 50)), 0.2)).isSameAs(near);
    }

    @Test
    void afterTheForgetTimeAnyFaceIsAcceptedAtOnce() {
        FacePicker p = new FacePicker(1);
        p.pick(List.of(face(50, 60, 50)), 0);
        FaceCandidate other = face(200, 40, 100);
        assertThat(p.pick(List.of(other), 1.5)).isSameAs(other);
    }

    @Test
    void plausibilityGatesJumpAndSize() {
        Box b = new Box(100, 100, 40, 40);
        assertThat(FacePicker.plausible(b, new Box(120, 100, 40, 40))).isTrue();
        assertThat(FacePicker.plausible(b, new Box(140, 100, 40, 40))).isFalse();
        assertThat(FacePicker.plausible(b, new Box(90, 90, 59, 59))).isTrue();
        assertThat(FacePicker.plausible(b, new Box(80, 80, 80, 80))).isFalse();
    }
}
