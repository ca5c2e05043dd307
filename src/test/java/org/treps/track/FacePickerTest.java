package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class FacePickerTest {
    private static FaceCandidate face(double x, double y, double size) {
        return new FaceCandidate(new Box(x, y, size, size), 0.9, null, null);
    }

    /** The owner (40 px at 50, 60): a visitor swaying on the spot, 2 px about, so known to move from the third frame. */
    private static FaceCandidate owner(int frame) {
        return face(50 + 2 * Math.sin(frame / 3.0), 60 + 2 * Math.cos(frame / 3.0), 40);
    }

    /** A nearer visitor (60 px) stepping in from the right over the first frames, then standing at x = 200. */
    private static FaceCandidate steppingIn(int frame) {
        return face(200 + 3 * Math.max(0, 6 - frame), 40, 60);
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
        p.pick(List.of(owner(0)), 0);
        // 1.5 times as wide: clearly larger; first seen at frame 1, so a second later is frame 31
        for (int i = 1; i < 31; i++) {
            FaceCandidate mine = owner(i);
            assertThat(p.pick(List.of(mine, steppingIn(i)), i / 30.0)).as("frame %d", i).isSameAs(mine);
        }
        FaceCandidate nearer = steppingIn(31);
        assertThat(p.pick(List.of(owner(31), nearer), 31 / 30.0)).isSameAs(nearer);
        // and from then on it owns the view
        FaceCandidate near = face(202, 41, 59);
        assertThat(p.pick(List.of(near, owner(32)), 32 / 30.0)).isSameAs(near);
    }

    @Test
    void aChallengerWhoseDetectionsDropOutBrieflyStillTakesOverAfterASecond() {
        FacePicker p = new FacePicker();
        p.pick(List.of(owner(0)), 0);
        // at 30 fps the detector misses the nearer face in every third frame: gaps of 1/30 s, far below the allowance
        int took = -1;
        for (int i = 1; i < 60 && took < 0; i++) {
            FaceCandidate nearer = steppingIn(i);
            List<FaceCandidate> seen = i % 3 == 0 ? List.of(owner(i)) : List.of(owner(i), nearer);
            if (p.pick(seen, i / 30.0) == nearer) took = i;
        }
        assertThat(took).as("frame the nearer face took over").isBetween(31, 33);
    }

    @Test
    void aChallengerGoneLongerThanTheAllowanceStartsItsSecondAgain() {
        FacePicker p = new FacePicker();
        p.pick(List.of(owner(0)), 0);
        for (int i = 1; i <= 20; i++) p.pick(List.of(owner(i), steppingIn(i)), i / 30.0);
        for (int i = 21; i <= 30; i++) p.pick(List.of(owner(i)), i / 30.0);   // a third of a second away
        // back at frame 31: its second counts from there, so at frame 45 (where an unbroken run would have won) the owner holds
        FaceCandidate nearer = steppingIn(31);
        for (int i = 31; i <= 60; i++) {
            FaceCandidate mine = owner(i);
            assertThat(p.pick(List.of(mine, nearer), i / 30.0)).as("frame %d", i).isSameAs(mine);
        }
        assertThat(p.pick(List.of(owner(61), nearer), 61 / 30.0)).isSameAs(nearer);
    }

    @Test
    void aPasserByLargerForLessThanASecondNeverTakesOver() {
        FacePicker p = new FacePicker();
        p.pick(List.of(owner(0)), 0);
        for (int i = 1; i < 90; i++) {
            // a passer-by crosses close to the camera for 0.6 s, then a slightly larger face (1.1x) stands beside the owner
            FaceCandidate other = i >= 10 && i < 28 ? face(10 + 10 * (i - 10), 150, 80) : walking(150, 60, 44, i);
            FaceCandidate mine = owner(i);
            assertThat(p.pick(List.of(other, mine), i / 30.0)).as("frame %d", i).isSameAs(mine);
        }
    }

    @Test
    void theOwnerGoneForHalfASecondLetsAnotherFaceOwnTheView() {
        FacePicker p = new FacePicker();
        p.pick(List.of(face(50, 60, 50)), 0);
        // another visitor walks in 0.3 s later, 2 px a frame
        for (int i = 0; i < 6; i++) assertThat(p.pick(List.of(face(200 + 2 * i, 40, 30)), 0.3 + i / 30.0)).as("owner only briefly gone").isNull();
        FaceCandidate other = face(212, 40, 30);
        assertThat(p.pick(List.of(other), 0.5)).isSameAs(other);
        assertThat(p.pick(List.of(face(50, 60, 50), face(214, 40, 30)), 0.55).box().x()).isEqualTo(214);
    }

    /** A visitor walking about: a small circle of 0.3 face widths, always moving. */
    private static FaceCandidate walking(double x, double y, double size, int frame) {
        return face(x + 0.3 * size * Math.cos(frame / 10.0), y + 0.3 * size * Math.sin(frame / 10.0), size);
    }

    /** A face whose box is centred at (x, y). */
    private static FaceCandidate centred(double x, double y, double size) {
        return face(x - size / 2, y - size / 2, size);
    }

    /**
     * A portrait on the wall (90 px, centred at 225, 75): its box jitters as the busy-room portrait's did (0.5 px in x,
     * 0.35 px in y, 1.5 % in width; seeded by the frame), nothing more.
     */
    private static FaceCandidate portrait(int frame) {
        Random r = new Random(1000 + frame);
        return centred(225 + 0.5 * r.nextGaussian(), 75 + 0.35 * r.nextGaussian(), 90 * Math.exp(0.015 * r.nextGaussian()));
    }

    @Test
    void aPortraitLargerThanTheVisitorNeverTakesTheView() {
        FacePicker p = new FacePicker();
        for (int i = 0; i < 300; i++) {
            FaceCandidate visitor = walking(40, 100, 40, i);
            // the portrait is 2.25 times as wide, for ten seconds: a visitor that large would have taken over in one
            List<FaceCandidate> seen = i == 0 ? List.of(visitor) : List.of(portrait(i), visitor);
            assertThat(p.pick(seen, i / 30.0)).as("frame %d", i).isSameAs(visitor);
        }
    }

    @Test
    void aPortraitAloneOwnsTheEmptyRoomForItsFirstSixFramesOnly() {
        FacePicker p = new FacePicker();
        for (int i = 0; i < 300; i++) {
            FaceCandidate still = portrait(i);
            // while the drift test gathers its frames it might be a visitor; after 0.2 s at 30 fps it is not
            FaceCandidate picked = p.pick(List.of(still), i / 30.0);
            if (i < 6) assertThat(picked).as("frame %d", i).isSameAs(still);
            else assertThat(picked).as("frame %d: scenery owns nothing", i).isNull();
        }
        assertThat(p.owner()).isNull();
    }

    @Test
    void aPortraitWithTheMeasuredJitterNeverOwnsTheRoomAfterItsFirstSixFrames() {
        // the busy-room portrait's box noise (0.5 px, 0.35 px, 1.5 % in width), for a minute, at two sizes
        for (double size : new double[] {24, 64}) {
            Random rng = new Random(31);
            FacePicker p = new FacePicker();
            for (int i = 0; i < 1800; i++) {
                double w = size * Math.exp(0.015 * rng.nextGaussian());
                FaceCandidate still = centred(200 + 0.5 * rng.nextGaussian(), 80 + 0.35 * rng.nextGaussian(), w);
                FaceCandidate picked = p.pick(List.of(still), i / 30.0);
                if (i >= 6) assertThat(picked).as("%.0f px, frame %d", size, i).isNull();
            }
        }
    }

    @Test
    void aSlowFarWalkerOwnsTheEmptyRoomWithinAFewFrames() {
        // a 20 px visitor 3-4 m away crossing the room at 0.4 px a frame, with the measured box noise: the drift test
        // knows them within 8 frames, so at most two frames go without a view after the first six
        Random rng = new Random(32);
        FacePicker p = new FacePicker();
        int missed = 0, lastMissed = -1;
        for (int i = 0; i < 60; i++) {
            FaceCandidate visitor = centred(60 + 0.4 * i + 0.5 * rng.nextGaussian(), 120 + 0.35 * rng.nextGaussian(), 20 * Math.exp(0.015 * rng.nextGaussian()));
            if (p.pick(List.of(visitor), i / 30.0) != visitor) {
                missed++;
                lastMissed = i;
            }
        }
        assertThat(missed).as("frames without the view").isLessThanOrEqualTo(2);
        assertThat(lastMissed).as("the last of them").isLessThan(9);
    }

    @Test
    void aPortraitThatHadTheViewHandsItToAVisitorOnceKnownStill() {
        FacePicker p = new FacePicker();
        int visitorFrom = -1;
        for (int i = 0; i < 150; i++) {
            FaceCandidate visitor = walking(40, 100, 40, i);
            // the portrait was there first, so it got the view; the smaller visitor cannot challenge it
            FaceCandidate picked = p.pick(i < 5 ? List.of(portrait(i)) : List.of(portrait(i), visitor), i / 30.0);
            if (picked == visitor && visitorFrom < 0) visitorFrom = i;
            if (visitorFrom >= 0) assertThat(picked).as("frame %d", i).isSameAs(visitor);
        }
        assertThat(visitorFrom).as("the frame the visitor got the view: the portrait's seventh, when it is scenery").isEqualTo(6);
    }

    @Test
    void aPortraitAVisitorHidForLongerThanItsTrackIsKeptIsSceneryFromTheFrameItReappears() {
        FacePicker p = new FacePicker();
        int i = 0;
        for (; i < 120; i++) p.pick(List.of(portrait(i)), i / 30.0);     // known scenery after 3 s
        for (; i < 300; i++) p.pick(List.of(), i / 30.0);                // hidden for 6 s: its track is forgotten
        for (; i < 330; i++) assertThat(p.pick(List.of(portrait(i)), i / 30.0)).as("frame %d", i).isNull();
    }

    @Test
    void aVisitorWhoStepsIntoWhereAPortraitWasIsAVisitorOnceTheyMove() {
        FacePicker p = new FacePicker();
        int i = 0;
        for (; i < 120; i++) p.pick(List.of(portrait(i)), i / 30.0);
        for (; i < 300; i++) p.pick(List.of(), i / 30.0);
        // a face first found at the portrait's place (it walked in behind something), then moving about (2.7 px a
        // frame): it starts as scenery and is a visitor once the drift test has three of its boxes (its third frame)
        int ownedFrom = -1;
        for (; i < 400; i++) {
            FaceCandidate visitor = walking(180 - 27, 30, 90, i - 300);
            if (p.pick(List.of(visitor), i / 30.0) == visitor && ownedFrom < 0) ownedFrom = i - 300;
        }
        assertThat(ownedFrom).as("frames until the visitor who moved got the view").isEqualTo(2);
    }

    @Test
    void forgettingEverythingForgetsWhereSceneryWas() {
        FacePicker p = new FacePicker();
        int i = 0;
        for (; i < 120; i++) p.pick(List.of(portrait(i)), i / 30.0);
        for (; i < 300; i++) p.pick(List.of(), i / 30.0);
        p.reset();
        FaceCandidate again = portrait(i);
        assertThat(p.pick(List.of(again), i / 30.0)).isSameAs(again);
    }

    @Test
    void aVisitorWhoWalkedInAndStandsVeryStillKeepsTheView() {
        FacePicker p = new FacePicker();
        for (int i = 0; i < 400; i++) {
            // walks in for half a second, then stands still with sub-pixel sway; a portrait hangs beside them
            FaceCandidate visitor = face(100 + 2 * Math.max(0, 15 - i) + 0.2 * Math.sin(i), 100, 50);
            FaceCandidate picked = p.pick(i == 0 ? List.of(visitor) : List.of(visitor, portrait(i)), i / 30.0);
            assertThat(picked).as("frame %d", i).isSameAs(visitor);
        }
    }

    @Test
    void aStillFaceClearlyLargerNeverChallenges() {
        FacePicker p = new FacePicker();
        p.pick(List.of(owner(0)), 0);
        // a still, larger face appears (a poster uncovered): never a challenger, at 2 s it still has not taken over
        for (int i = 1; i <= 60; i++) {
            FaceCandidate mine = owner(i);
            assertThat(p.pick(List.of(mine, face(200, 40, 60)), i / 30.0)).as("frame %d", i).isSameAs(mine);
        }
        assertThat(p.owner()).isEqualTo(owner(60).box());
    }

    @Test
    void aFaceThatNeverMovedOwnsNothingAfterItsFirstSixFramesEvenAtStartUp() {
        // a visitor standing perfectly still in front of the kiosk when it starts cannot be told from a portrait
        FacePicker p = new FacePicker();
        FaceCandidate still = face(100, 100, 50);
        for (int i = 0; i < 6; i++) assertThat(p.pick(List.of(still), i / 30.0)).as("frame %d", i).isSameAs(still);
        assertThat(p.pick(List.of(still), 6 / 30.0)).isNull();
        // once they move they are a visitor, and keep the view when they stand still again
        for (int i = 7; i < 10; i++) p.pick(List.of(face(100 + 2 * (i - 6), 100, 50)), i / 30.0);
        FaceCandidate settled = face(106, 100, 50);
        for (int i = 10; i < 200; i++) assertThat(p.pick(List.of(settled), i / 30.0)).as("frame %d", i).isSameAs(settled);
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
