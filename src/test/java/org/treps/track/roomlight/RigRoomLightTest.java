package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.treps.model.CameraPose;
import org.treps.model.CameraRig;
import org.treps.model.RigCamera;
import org.treps.model.RoomLight;
import org.treps.track.Frame;

/**
 * The room light of a rig (docs/room-light.md, "Several cameras"): three cameras' frames of five lamps at known
 * places ({@link RigRoomScene}), each camera measured at its own pose and the lamps merged. Writes the figures to
 * target/rig-room-light.md.
 */
class RigRoomLightTest {
    /** The estimator's tolerance in RoomLightEstimatorTest; colour too. */
    static final double DEGREES = 5, XY = 0.01;
    static CameraRig rig;
    static List<RoomLight> own;
    static RoomLight merged;
    static final List<String> rows = new ArrayList<>();

    @BeforeAll static void measure() {
        rig = RigRoomScene.rig();
        own = new ArrayList<>();
        for (int i = 0; i < rig.size(); i++) {
            Mat frame = RigRoomScene.frame(rig, i, 17 + i);
            RigCamera c = rig.get(i);
            own.add(RoomLightEstimator.measure(frame, c.fovDegrees(), c.pose()));
            frame.release();
        }
        merged = RoomLightMerge.merge(own);
    }

    @Test void theSceneShowsEachLampToTheCamerasItIsMeantFor() {
        // the test's own premise, from the pinhole alone: otherwise the checks below would prove nothing
        boolean[][] seen = {{false, true, false}, {true, true, false}, {true, false, false}, {false, false, true}, {false, false, true}};
        for (int k = 0; k < RigRoomScene.LAMPS.size(); k++)
            for (int i = 0; i < rig.size(); i++) {
                RigRoomScene.Lamp l = RigRoomScene.LAMPS.get(k);
                boolean whole = RigRoomScene.sees(rig.get(i), l, 20), near = RigRoomScene.sees(rig.get(i), l, -20);
                if (seen[k][i]) assertThat(whole).as(l.name() + " in camera " + i).isTrue();
                else assertThat(near).as(l.name() + " nowhere near camera " + i + "'s frame").isFalse();
            }
    }

    @Test void aLampOnlyTheLeftCameraSeesIsInItsDirectionInTheScreenFrame() {
        RigRoomScene.Lamp left = RigRoomScene.LEFT;
        assertThat(nearestAngle(own.get(0), left)).as("the centre camera does not see it").isGreaterThan(20);
        RoomLight.Lamp found = nearest(merged, left);
        rows.add(row("left, merged", left, found));
        assertThat(left.degreesTo(found)).as("left lamp's direction, degrees off").isLessThan(DEGREES);
        assertThat(left.chromaticityErrorOf(found)).as("left lamp's xy").isLessThan(XY);
        // the pose turned it: read as if the camera looked straight out, it would be 40 degrees off
        Mat frame = RigRoomScene.frame(rig, 1, 18);
        RigCamera c = rig.get(1);
        RoomLight straight = RoomLightEstimator.measure(frame, c.fovDegrees(), CameraPose.at(c.pose().xM(), c.pose().yM(), c.pose().zM()));
        frame.release();
        assertThat(nearestAngle(straight, left)).as("without the pose's yaw").isGreaterThan(30);
    }

    @Test void aLampTwoCamerasSeeCountsOnceInItsDirection() {
        RigRoomScene.Lamp shared = RigRoomScene.SHARED;
        assertThat(nearestAngle(own.get(0), shared)).as("camera 0 sees it").isLessThan(DEGREES);
        assertThat(nearestAngle(own.get(1), shared)).as("camera 1 sees it").isLessThan(DEGREES);
        double apart = nearest(own.get(0), shared).degreesTo(nearest(own.get(1), shared));
        rows.add(String.format(Locale.ROOT, "| shared: camera 0 and camera 1 disagree by | %.2f ° | |", apart));
        long near = merged.lamps().stream().filter(l -> shared.degreesTo(l) < 2 * RoomLightMerge.SAME_LAMP_DEGREES).count();
        assertThat(near).as("one lamp where both cameras see it").isEqualTo(1);
        RoomLight.Lamp found = nearest(merged, shared);
        rows.add(row("shared, merged", shared, found));
        assertThat(shared.degreesTo(found)).isLessThan(DEGREES);
        // the views' mean: between the two, not one of them
        double to0 = found.degreesTo(nearest(own.get(0), shared)), to1 = found.degreesTo(nearest(own.get(1), shared));
        assertThat(to0 + to1).as("between the two views").isCloseTo(apart, org.assertj.core.data.Offset.offset(0.05));
        assertThat(Math.min(to0, to1)).as("not one view alone").isGreaterThan(0.1 * apart);
        assertThat(shared.chromaticityErrorOf(found)).isLessThan(XY);
    }

    @Test void aLampTwoCamerasSeeIsTriangulatedNearerTheTruthThanTheirDirectionsMean() {
        List<RoomLightMerge.View> views = new ArrayList<>();
        for (int i = 0; i < rig.size(); i++) views.add(new RoomLightMerge.View(i, rig.get(i).pose(), own.get(i)));
        RoomLightMerge.Merged posed = RoomLightMerge.mergeAtPoses(views);
        RigRoomScene.Lamp shared = RigRoomScene.SHARED;
        RoomLightMerge.MergedLamp found = posed.lamps().stream().min(Comparator.comparingDouble(m -> shared.degreesTo(m.lamp()))).orElseThrow();
        assertThat(found.cameras()).containsExactly(0, 1);
        assertThat(found.triangulated()).isTrue();
        double truth = Math.sqrt(shared.x() * shared.x() + shared.y() * shared.y() + shared.z() * shared.z());
        double tri = shared.degreesTo(found.lamp()), mean = shared.degreesTo(nearest(merged, shared));
        rows.add(row("shared, triangulated", shared, found.lamp()));
        rows.add(String.format(Locale.ROOT, "| shared, triangulated distance: %.3f m (truth %.3f m) | | |", found.distanceM(), truth));
        assertThat(found.distanceM() / truth).as("distance over the truth").isBetween(0.95, 1.05);
        assertThat(tri).as("triangulated, degrees off").isLessThan(1);
        assertThat(tri).as("better than the direction-only merge's %.2f degrees", mean).isLessThan(mean / 3);
        // the rest are one camera's each: the same as by direction, colour and strength too
        assertThat(posed.light().lamps()).hasSameSizeAs(merged.lamps());
        for (int k = 0; k < posed.lamps().size(); k++) {
            RoomLightMerge.MergedLamp m = posed.lamps().get(k);
            assertThat(m.lamp().strength()).isEqualTo(merged.lamps().get(k).strength());
            if (m != found) {
                assertThat(m.cameras()).hasSize(1);
                assertThat(m.lamp().degreesTo(merged.lamps().get(k))).isLessThan(1e-6);
            }
        }
        assertThat(posed.light().ambientGreen()).isEqualTo(merged.ambientGreen());
    }

    @Test void theStrongestFourOfAllCamerasAreKept() {
        assertThat(nearestAngle(own.get(2), RigRoomScene.FAINT)).as("camera 2 sees the faint lamp").isLessThan(DEGREES);
        assertThat(merged.lamps()).as("four of five lamps").hasSize(RoomLight.MAX_LAMPS);
        for (RigRoomScene.Lamp l : List.of(RigRoomScene.LEFT, RigRoomScene.SHARED, RigRoomScene.CENTRE, RigRoomScene.RIGHT)) {
            RoomLight.Lamp found = nearest(merged, l);
            if (l != RigRoomScene.LEFT && l != RigRoomScene.SHARED) rows.add(row(l.name() + ", merged", l, found));
            assertThat(l.degreesTo(found)).as(l.name()).isLessThan(DEGREES);
        }
        assertThat(nearestAngle(merged, RigRoomScene.FAINT)).as("the faint lamp, the weakest, is left out").isGreaterThan(10);
        assertThat(merged.lamps()).isSortedAccordingTo(Comparator.comparingDouble(RoomLight.Lamp::strength).reversed());
    }

    @Test void oneCameraIsMeasuredAsBeforeToTheBit() {
        for (String name : List.of("all_on_0", "warm_off_0", "visitor_3")) {
            Mat frame = RoomScene.frame(name);
            RoomLight before = RoomLightEstimator.measure(frame, RoomScene.camera());
            RoomLight posed = RoomLightEstimator.measure(frame, RoomScene.FOV, CameraPose.at(0, 0, RoomScene.CAMERA_Z));
            frame.release();
            assertThat(posed).as(name).isEqualTo(before);
            assertThat(RoomLightMerge.merge(List.of(before))).as("one camera's estimate, merged").isSameAs(before);
        }
    }

    @AfterAll static void write() throws Exception {
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target/rig-room-light.md"), "| lamp | direction error ° | xy error |\n|---|---|---|\n"
                + String.join("\n", rows) + "\n");
    }

    @Test void theRigMeterStartsFromEveryCameraAndLetsAStoppedCamerasLampsGo() {
        long[] clock = {0};
        RigRoomLightMeter meter = new RigRoomLightMeter(rig, () -> true, () -> clock[0]);
        List<Mat> frames = new ArrayList<>();
        for (int i = 0; i < rig.size(); i++) frames.add(RigRoomScene.frame(rig, i, 17 + i));
        List<RoomLight> heard = new ArrayList<>();
        List<Double> heardAt = new ArrayList<>();
        meter.addListener(e -> {
            heard.add(e);
            heardAt.add(clock[0] / 1e9);
        });
        try {
            // ten frames a second per camera, the cameras 30 ms apart; camera 1 (the left lamp's) stops after 1 s
            for (int n = 0; n < 35; n++)
                for (int i = 0; i < rig.size(); i++) {
                    if (i == 1 && n >= 10) continue;
                    clock[0] = n * 100_000_000L + i * 30_000_000L;
                    meter.accept(new Frame(frames.get(i), n, clock[0]), i);
                    if (n == 0 && i == 2) {
                        // the first estimate waits for the last camera, and is the room as all of them see it
                        assertThat(heard).as("estimates heard in the first round").hasSize(1);
                        RoomLight first = heard.get(0);
                        assertThat(first.lamps()).hasSize(RoomLight.MAX_LAMPS);
                        for (int k = 0; k < RoomLight.MAX_LAMPS; k++)
                            assertThat(first.lamps().get(k).strength()).as("lamp %d at full strength at once", k).isEqualTo(merged.lamps().get(k).strength());
                    }
                    if (n == 9 && i == 2) {
                        for (RigRoomScene.Lamp l : List.of(RigRoomScene.LEFT, RigRoomScene.SHARED, RigRoomScene.CENTRE, RigRoomScene.RIGHT))
                            assertThat(nearestAngle(meter.latest(), l)).as(l.name()).isLessThan(DEGREES);
                    }
                }
        } finally {
            frames.forEach(Mat::release);
        }
        // camera 1's last frame at 0.93 s: stale 0.5 s later, then held and faded as any lamp not seen
        double gone = Double.NaN;
        for (int k = heard.size() - 1; k >= 0 && nearestAngle(heard.get(k), RigRoomScene.LEFT) > 20; k--) gone = heardAt.get(k);
        double lastFrame = 9 * 0.1 + 0.03;
        rows.add(String.format(Locale.ROOT, "| left lamp gone after its camera's last frame | %.2f s | |", gone - lastFrame));
        assertThat(gone - lastFrame).as("gone after the camera stopped, s").isBetween(RigRoomLightMeter.STALE_SECONDS,
                RigRoomLightMeter.STALE_SECONDS + RoomLightSmoother.GONE_WITHIN + 0.1);
        RoomLight end = meter.latest();
        assertThat(nearestAngle(end, RigRoomScene.LEFT)).as("the left lamp, seen by the stopped camera only, is gone").isGreaterThan(20);
        assertThat(nearestAngle(end, RigRoomScene.SHARED)).as("the shared lamp stays: camera 0 sees it").isLessThan(DEGREES);
        assertThat(end.lamps()).as("the faint lamp takes the free place").hasSize(RoomLight.MAX_LAMPS);
    }

    private static String row(String what, RigRoomScene.Lamp l, RoomLight.Lamp found) {
        return String.format(Locale.ROOT, "| %s | %.2f | %.4f |", what, l.degreesTo(found), l.chromaticityErrorOf(found));
    }

    static RoomLight.Lamp nearest(RoomLight e, RigRoomScene.Lamp lamp) {
        return e.lamps().stream().min(Comparator.comparingDouble(lamp::degreesTo)).orElseThrow();
    }

    static double nearestAngle(RoomLight e, RigRoomScene.Lamp lamp) {
        return e.lamps().stream().mapToDouble(lamp::degreesTo).min().orElse(180);
    }
}
