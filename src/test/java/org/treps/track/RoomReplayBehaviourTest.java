package org.treps.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraSettings;

/**
 * Ownership and distance on the gallery-room replays (make_room_replays.py), with default settings (mirroring off:
 * the truth is in camera pixels). Each replay's truth.csv holds the eye of the visitor who should own the view.
 */
class RoomReplayBehaviourTest {
    private static final CameraSettings DEFAULTS = CameraSettings.defaults().withMirror(false);

    private static boolean onOwner(Replay.Step s) {
        return s.event().rawEye() != null && s.event().rawEye().distance(s.truth().eye()) <= 0.5 * s.truth().faceWidth();
    }

    @Test
    void walkingTowardsTheCameraTheDistanceFollowsWithin15Percent() {
        List<Replay.Step> steps = new Replay("approach").run(DEFAULTS);
        Replay.Step first = steps.stream().filter(s -> s.event().detected()).findFirst().orElseThrow();
        Replay.Step last = steps.get(steps.size() - 1);
        assertThat(first.truth().distanceM() / last.truth().distanceM()).as("the replay's distance falls threefold").isBetween(2.8, 3.2);
        for (Replay.Step s : steps) {
            if (s.truth().frame() < first.truth().frame() + 3) continue;   // the smoothing settles
            double d = s.event().distanceM();
            assertThat(d / s.truth().distanceM()).as("frame %d: %.3f m for %.3f m", s.truth().frame(), d, s.truth().distanceM()).isBetween(0.85, 1.15);
            // and relative to the first frame, whatever a calibration would change
            double ratio = (d / first.event().distanceM()) / (s.truth().distanceM() / first.truth().distanceM());
            assertThat(ratio).as("frame %d relative to the first", s.truth().frame()).isBetween(0.85, 1.15);
        }
    }

    @Test
    void inACrowdTheOwnerKeepsTheViewWhileAPasserByIsBrieflyLarger() {
        List<Replay.Step> steps = new Replay("crowd").run(DEFAULTS);
        for (Replay.Step s : steps)
            if (s.event().detected()) assertThat(onOwner(s)).as("frame %d: %s", s.truth().frame(), s.event().rawEye()).isTrue();
        assertThat(steps.stream().filter(RoomReplayBehaviourTest::onOwner).count()).isGreaterThanOrEqualTo(Math.round(0.95 * steps.size()));
    }

    @Test
    void aNearerVisitorStandingForOneSecondTakesOverNotBefore() {
        List<Replay.Step> steps = new Replay("handover").run(DEFAULTS);
        // the first visitor steps in over 0.2 s and then stands where they are in frame 39 (the truth's last frame on them)
        Replay.Truth standing = steps.get(39).truth(), b = steps.get(steps.size() - 1).truth();
        int switched = -1;
        for (Replay.Step s : steps) {
            TrackingEvent e = s.event();
            if (e.rawEye() == null) continue;
            Replay.Truth a = s.truth().frame() < 40 ? s.truth() : standing;
            boolean onB = e.rawEye().distance(b.eye()) < 0.5 * b.faceWidth();
            if (onB && switched < 0) switched = s.truth().frame();
            if (!onB) assertThat(e.rawEye().distance(a.eye())).as("frame %d", s.truth().frame()).isLessThan(0.5 * a.faceWidth());
            if (switched >= 0) assertThat(onB).as("frame %d: the view went back", s.truth().frame()).isTrue();
        }
        // the newcomer stands from frame 10 (1/3 s): at least 1 s later, and within another half second of being seen
        assertThat(switched).isBetween(40, 55);
    }

    @Test
    void aVisitorWhoLeavesAndComesBackElsewhereIsFollowedAgain() {
        List<Replay.Step> steps = new Replay("leave_return").run(DEFAULTS);
        for (Replay.Step s : steps) {
            if (!s.truth().present()) assertThat(s.event().detected()).as("frame %d has nobody", s.truth().frame()).isFalse();
            else if (s.truth().frame() >= 43) assertThat(onOwner(s)).as("frame %d", s.truth().frame()).isTrue();
        }
        // while gone, the view holds and then eases back; once back it follows the new place
        assertThat(steps.get(59).event().eye().distance(steps.get(59).truth().eye())).isLessThan(3);
    }

    @Test
    void aPortraitOnTheWallOwnsTheEmptyRoomForAtMostAFifthOfASecondAtStartUpAndNeverTakesTheViewFromTheVisitor() {
        List<Replay.Step> steps = new Replay("busy_portrait").run(DEFAULTS);
        int arrives = steps.stream().filter(s -> s.truth().present()).findFirst().orElseThrow().truth().frame();
        int onPortrait = 0;
        for (Replay.Step s : steps) {
            // on the wall from the first frame: its box never drifts beyond the detector's noise, so after its first
            // six frames (0.2 s) it is scenery, also at start-up
            if (!s.truth().present() && s.event().detected()) {
                onPortrait++;
                assertThat(s.truth().seconds()).as("frame %d: the portrait owns the empty room", s.truth().frame()).isLessThan(0.2);
            }
            // the portrait is 1.8 times the visitor's width, and never takes the view from them
            if (s.truth().present() && s.event().detected()) assertThat(onOwner(s)).as("frame %d: %s", s.truth().frame(), s.event().rawEye()).isTrue();
        }
        assertThat(onPortrait).as("frames the portrait owned").isLessThanOrEqualTo(6);
        assertThat(steps.stream().filter(s -> s.truth().frame() >= arrives && onOwner(s)).count())
                .as("frames on the visitor of " + (steps.size() - arrives)).isGreaterThanOrEqualTo(Math.round(0.95 * (steps.size() - arrives)));
    }

    @Test
    void aVisitorWhoWalkedInAndStandsVeryStillKeepsTheViewPastTheSceneryTime() {
        List<Replay.Step> steps = new Replay("busy_still").run(DEFAULTS);
        // they step in over 0.4 s, then stand still with sub-pixel sway for 3.6 s: they moved once, so they are a visitor
        for (Replay.Step s : steps)
            if (s.truth().seconds() > 0.2) assertThat(onOwner(s)).as("frame %d: %s", s.truth().frame(), s.event().rawEye()).isTrue();
    }

    @Test
    void aSmallFarOwnerAmongFiveLargerFacesIsFollowedThroughout() {
        List<Replay.Step> steps = new Replay("busy_small_owner").run(DEFAULTS);
        // the tiled detector follows four faces: the owner (20 px) and the largest of the five others (22-24 px)
        for (Replay.Step s : steps)
            if (s.event().detected()) assertThat(onOwner(s)).as("frame %d: %s", s.truth().frame(), s.event().rawEye()).isTrue();
        assertThat(steps.stream().filter(RoomReplayBehaviourTest::onOwner).count()).isGreaterThanOrEqualTo(Math.round(0.95 * steps.size()));
    }
}
