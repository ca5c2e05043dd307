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
        FacePicker p = new FacePicker();
        FaceCandidate big = face(200, 50, 80);
        assertThat(p.pick(List.of(face(10, 10, 40), big, face(100, 100, 60)), 0)).isSameAs(big);
    }

    @Test
    void aSuddenLargeFaceElsewhereIsIgnoredWhileTheTrackedOneIsSeen() {
        FacePicker p = new FacePicker();
        FaceCandidate viewer = face(50, 60, 50);
        p.pick(List.of(viewer), 0);
        FaceCandidate viewerAgain = face(52, 61, 51);
        assertThat(p.pick(List.of(viewerAgain, face(180, 20, 120)), 1 / 30.0)).isSameAs(viewerAgain);
    }

    @Test
    void aClearlyLargerFaceTakesOverAfterOneSecondNotBefore() {
        FacePicker p = new FacePicker();
        FaceCandidate owner = face(50, 60, 40);
        p.pick(List.of(owner), 0);
        FaceCandidate nearer = face(200, 40, 60);   // 1.5 times as wide: clearly larger
        // first seen at frame 1, so a second later is frame 31
        for (int i = 1; i < 31; i++) assertThat(p.pick(List.of(owner, nearer), i / 30.0)).as("frame %d", i).isSameAs(owner);
        assertThat(p.pick(List.of(owner, nearer), 31 / 30.0)).isSameAs(nearer);
        // and from then on it owns the view
        FaceCandidate near = face(202, 41, 59);
        assertThat(p.pick(List.of(near, owner), 32 / 30.0)).isSameAs(near);
    }

    @Test
    void aChallengerWhoseDetectionsDropOutBrieflyStillTakesOverAfterASecond() {
        FacePicker p = new FacePicker();
        FaceCandidate owner = face(50, 60, 40);
        p.pick(List.of(owner), 0);
        FaceCandidate nearer = face(200, 40, 60);
        // at 30 fps the detector misses the nearer face in every third frame: gaps of 1/30 s, far below the allowance
        int took = -1;
        for (int i = 1; i < 60 && took < 0; i++) {
            List<FaceCandidate> seen = i % 3 == 0 ? List.of(owner) : List.of(owner, nearer);
            if (p.pick(seen, i / 30.0) == nearer) took = i;
        }
        assertThat(took).as("frame the nearer face took over").isBetween(31, 33);
    }

    @Test
    void aChallengerGoneLongerThanTheAllowanceStartsItsSecondAgain() {
        FacePicker p = new FacePicker();
        FaceCandidate owner = face(50, 60, 40);
        p.pick(List.of(owner), 0);
        FaceCandidate nearer = face(200, 40, 60);
        for (int i = 1; i <= 20; i++) p.pick(List.of(owner, nearer), i / 30.0);
        for (int i = 21; i <= 30; i++) p.pick(List.of(owner), i / 30.0);   // a third of a second away
        // back at frame 31: its second counts from there, so at frame 45 (where an unbroken run would have won) the owner holds
        for (int i = 31; i <= 60; i++) assertThat(p.pick(List.of(owner, nearer), i / 30.0)).as("frame %d", i).isSameAs(owner);
        assertThat(p.pick(List.of(owner, nearer), 61 / 30.0)).isSameAs(nearer);
    }

    @Test
    void aPasserByLargerForLessThanASecondNeverTakesOver() {
        FacePicker p = new FacePicker();
        FaceCandidate owner = face(50, 60, 40);
        p.pick(List.of(owner), 0);
        for (int i = 1; i < 90; i++) {
            // a passer-by crosses close to the camera for 0.6 s, then a slightly larger face (1.1x) stands beside the owner
            FaceCandidate other = i >= 10 && i < 28 ? face(10 + 10 * (i - 10), 150, 80) : face(150, 60, 44);
            assertThat(p.pick(List.of(other, owner), i / 30.0)).as("frame %d", i).isSameAs(owner);
        }
    }

    @Test
    void theOwnerGoneForHalfASecondLetsAnotherFaceOwnTheView() {
        FacePicker p = new FacePicker();
        p.pick(List.of(face(50, 60, 50)), 0);
        FaceCandidate other = face(200, 40, 30);
        assertThat(p.pick(List.of(other), 0.3)).as("owner only briefly gone").isNull();
        assertThat(p.pick(List.of(other), 0.5)).isSameAs(other);
        assertThat(p.pick(List.of(face(50, 60, 50), face(201, 40, 30)), 0.55).box().x()).isEqualTo(201);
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
