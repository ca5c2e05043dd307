package org.treps.track.roomlight;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.CameraPose;
import org.treps.model.RoomLight;
import org.treps.track.PinholeCamera;
import org.treps.track.PixelPoint;
import org.treps.track.WindowEye.Vec;

/**
 * A lamp two cameras see, triangulated (RoomLightMerge.mergeAtPoses) on analytic views: a lamp at a known 3-D point,
 * its pixel in each camera from {@link PinholeCamera} (the tracker's pose convention, not the estimator's), read back
 * to a direction by the estimator's own pixel-to-direction step with its 3 m depth guess. The triangulated direction
 * from the canvas centre must be the true one and beat the direction-only merge; rays that cannot say where the lamp
 * is must leave the direction-only merge's answer.
 */
class RoomLightTriangulationTest {
    static final int W = 320, H = 240;
    /** The cameras of src/test/resources/track/multicam_arc/rig.properties: centre, 0.45 m left turned left, right turned right. */
    static final CameraPose CENTRE = new CameraPose(0, 0.36, 0.02, 0, -8), LEFT = new CameraPose(-0.45, 0.36, 0.02, -40, -8),
            RIGHT = new CameraPose(0.45, 0.36, 0.02, 40, -8);
    static final double FOV = 60, FOV_SIDE = 70;

    @Test void aLampTwoCamerasSeeIsWhereItIsNotWhereTheDepthGuessPutsIt() {
        Vec lamp = new Vec(-1.6, 1.2, 4.8);   // RigRoomScene's shared lamp
        List<RoomLightMerge.View> views = List.of(view(0, CENTRE, FOV, lamp, 0, 0), view(1, LEFT, FOV_SIDE, lamp, 0, 0));
        RoomLightMerge.Merged merged = RoomLightMerge.mergeAtPoses(views);
        assertThat(merged.lamps()).hasSize(1);
        RoomLightMerge.MergedLamp m = merged.lamps().get(0);
        assertThat(m.cameras()).containsExactly(0, 1);
        assertThat(m.triangulated()).isTrue();
        assertThat(m.distanceM()).as("distance from the canvas centre, m").isCloseTo(lamp.length(), org.assertj.core.data.Offset.offset(1e-6));
        assertThat(degrees(lamp, m.lamp())).as("triangulated, degrees off").isLessThan(1e-4);
        assertThat(merged.light().lamps()).containsExactly(m.lamp());
        double directionOnly = degrees(lamp, RoomLightMerge.merge(List.of(views.get(0).light(), views.get(1).light())).lamps().get(0));
        assertThat(directionOnly).as("the direction-only merge keeps the depth guess's error").isGreaterThan(2);
    }

    @Test void withPixelNoiseTriangulationBeatsTheDirectionOnlyMergeEverywhereInTheOverlap() throws java.io.IOException {
        Random random = new Random(24);
        List<Double> tri = new ArrayList<>(), mean = new ArrayList<>();
        while (tri.size() < 300) {
            // anywhere the centre and the left camera both see, 2 to 8 m out: nearer or further the two views' depth
            // guesses part by more than the 8 degrees within which they are taken for one lamp at all
            double d = 2 + 6 * random.nextDouble(), az = Math.toRadians(-35 + 30 * random.nextDouble()),
                    el = Math.toRadians(-5 + 25 * random.nextDouble());
            Vec lamp = new Vec(d * Math.sin(az) * Math.cos(el), 0.36 + d * Math.sin(el), d * Math.cos(az) * Math.cos(el));
            double[] noise = {0.3 * random.nextGaussian(), 0.3 * random.nextGaussian(), 0.3 * random.nextGaussian(), 0.3 * random.nextGaussian()};
            RoomLightMerge.View a = view(0, CENTRE, FOV, lamp, noise[0], noise[1]), b = view(1, LEFT, FOV_SIDE, lamp, noise[2], noise[3]);
            if (a == null || b == null) continue;
            RoomLightMerge.MergedLamp m = RoomLightMerge.mergeAtPoses(List.of(a, b)).lamps().get(0);
            RoomLight direction = RoomLightMerge.merge(List.of(a.light(), b.light()));
            assertThat(direction.lamps()).as("one lamp by direction too").hasSize(1);
            assertThat(m.cameras()).containsExactly(0, 1);
            tri.add(degrees(lamp, m.lamp()));
            mean.add(degrees(lamp, direction.lamps().get(0)));
        }
        java.nio.file.Files.createDirectories(java.nio.file.Path.of("target"));
        java.nio.file.Files.writeString(java.nio.file.Path.of("target/room-light-triangulation.md"), String.format(java.util.Locale.ROOT,
                "| 300 lamps 2-8 m, 0.3 px noise | median ° | 95th ° | worst ° |\n|---|---|---|---|\n| triangulated | %.3f | %.3f | %.3f |\n"
                        + "| direction-only | %.3f | %.3f | %.3f |\n", percentile(tri, 0.5), percentile(tri, 0.95), percentile(tri, 1),
                percentile(mean, 0.5), percentile(mean, 0.95), percentile(mean, 1)));
        // a third of a pixel is 0.08 degrees to these cameras: what is left is the depth it leaves uncertain
        assertThat(percentile(tri, 0.5)).as("triangulated, median degrees off").isLessThan(0.2);
        assertThat(percentile(tri, 1.0)).as("triangulated, worst degrees off").isLessThan(1.0);
        assertThat(percentile(mean, 0.5)).as("direction-only, median degrees off").isGreaterThan(4 * percentile(tri, 0.5));
    }

    @Test void threeCamerasMeetInOnePoint() {
        Vec lamp = new Vec(0.3, 0.9, 3.5);
        CameraPose turnedLess = new CameraPose(-0.45, 0.36, 0.02, -10, -8), below = new CameraPose(0.6, -0.5, 0.02, 5, 10);
        List<RoomLightMerge.View> views = List.of(view(0, CENTRE, FOV, lamp, 0.2, -0.1), view(1, turnedLess, FOV_SIDE, lamp, -0.2, 0.2),
                view(2, RIGHT, FOV_SIDE, new Vec(3, 1, 2), 0, 0), view(5, below, FOV_SIDE, lamp, 0.1, 0.1));
        RoomLightMerge.Merged merged = RoomLightMerge.mergeAtPoses(views);
        assertThat(merged.lamps()).hasSize(2);
        RoomLightMerge.MergedLamp m = merged.lamps().stream().filter(l -> l.cameras().size() == 3).findFirst().orElseThrow();
        assertThat(m.cameras()).containsExactly(0, 1, 5);
        assertThat(m.triangulated()).isTrue();
        assertThat(m.distanceM()).isCloseTo(lamp.length(), org.assertj.core.data.Offset.offset(0.03));
        assertThat(degrees(lamp, m.lamp())).isLessThan(0.1);
        RoomLightMerge.MergedLamp own = merged.lamps().stream().filter(l -> l.cameras().size() == 1).findFirst().orElseThrow();
        assertThat(own.cameras()).containsExactly(2);
        assertThat(own.triangulated()).isFalse();
        assertThat(own.lamp().degreesTo(views.get(2).light().lamps().get(0))).as("a lamp one camera sees is where it saw it").isLessThan(1e-6);
    }

    @Test void raysThatCannotPlaceTheLampKeepTheDirectionOnlyMerge() {
        // a lamp so far that two cameras 0.1 m apart see it along parallel rays, to within the estimator's noise
        CameraPose near = new CameraPose(0.1, 0.36, 0.02, 10, -8);
        Vec far = new Vec(-300, 200, 1000);
        assertFallsBack("far", view(0, CENTRE, FOV, far, 0, 0), view(1, near, FOV_SIDE, far, 0, 0));
        // rays that part: where they come nearest is behind the cameras
        assertFallsBack("parting rays", view(0, CENTRE, FOV, new Vec(-1.0, 1.0, 5.0), 0, 0), view(1, near, FOV_SIDE, new Vec(-0.75, 1.0, 5.0), 0, 0));
        // two lamps 0.4 m apart one above the other, one in each camera: within 8 degrees, but their rays miss by 2
        Vec a = new Vec(-1.6, 1.2, 4.8), b = new Vec(-1.6, 1.6, 4.8);
        assertFallsBack("two lamps", view(0, CENTRE, FOV, a, 0, 0), view(1, LEFT, FOV_SIDE, b, 0, 0));
        // two cameras in one place (turned apart): no baseline
        CameraPose turned = new CameraPose(0, 0.36, 0.02, -30, -8);
        assertFallsBack("one place", view(0, CENTRE, FOV, a, 0.3, 0), view(1, turned, FOV_SIDE, a, -0.3, 0));
        // cameras on the side walls looking across the screen both see a point behind its plane (a reflection in
        // the glass, a lamp in the next room through a doorway): where their rays meet is no lamp that lights the painting
        CameraPose fromLeft = new CameraPose(-2.9, 0.4, 0.05, 80, 0), fromRight = new CameraPose(2.9, 0.4, 0.05, -80, 0);
        Vec behind = new Vec(0, 0.5, -0.75);
        assertThat(org.treps.track.Triangulation.nearest(List.of(ray(fromLeft, behind), ray(fromRight, behind))).point().z())
                .as("the rays do meet there (the premise)").isCloseTo(-0.75, org.assertj.core.data.Offset.offset(1e-6));
        assertFallsBack("behind the screen", view(0, fromLeft, FOV_SIDE, behind, 0, 0), view(1, fromRight, FOV_SIDE, behind, 0, 0));
    }

    @Test void oneCameraComesBackAsItIs() {
        RoomLightMerge.View v = view(3, LEFT, FOV_SIDE, new Vec(-2, 1, 3), 0, 0);
        RoomLightMerge.Merged m = RoomLightMerge.mergeAtPoses(List.of(v));
        assertThat(m.light()).isSameAs(v.light());
        assertThat(m.lamps()).singleElement().satisfies(l -> {
            assertThat(l.cameras()).containsExactly(3);
            assertThat(l.triangulated()).isFalse();
        });
        assertThat(RoomLightMerge.mergeAtPoses(List.of()).light()).isEqualTo(RoomLight.DARK);
    }

    private static void assertFallsBack(String what, RoomLightMerge.View a, RoomLightMerge.View b) {
        assertThat(a).as(what + ": camera 0 sees it").isNotNull();
        assertThat(b).as(what + ": camera 1 sees it").isNotNull();
        RoomLightMerge.Merged m = RoomLightMerge.mergeAtPoses(List.of(a, b));
        RoomLight direction = RoomLightMerge.merge(List.of(a.light(), b.light()));
        assertThat(direction.lamps()).as(what + ": one lamp by direction (the premise)").hasSize(1);
        assertThat(m.lamps()).as(what).hasSize(1);
        assertThat(m.lamps().get(0).cameras()).as(what).containsExactly(0, 1);
        assertThat(m.lamps().get(0).triangulated()).as(what + ": not triangulated").isFalse();
        assertThat(m.light()).as(what + ": the direction-only merge").isEqualTo(direction);
    }

    /** Camera {@code camera}'s estimate of one lamp at {@code p}, its pixel moved by du, dv; null when it cannot see it. */
    static RoomLightMerge.View view(int camera, CameraPose pose, double fov, Vec p, double du, double dv) {
        RoomLight light = viewOf(pose, fov, p, du, dv);
        return light == null ? null : new RoomLightMerge.View(camera, pose, light);
    }

    static RoomLight viewOf(CameraPose pose, double fov, Vec p, double du, double dv) {
        PinholeCamera cam = new PinholeCamera(pose, fov, W, H);
        PixelPoint px = cam.project(p);
        if (px == null || px.x() < 0 || px.x() > W || px.y() < 0 || px.y() > H) return null;
        double[] d = RoomLightEstimator.direction(px.x() + du - W / 2.0, px.y() + dv - H / 2.0, cam.focalPixels(), pose);
        return new RoomLight(List.of(new RoomLight.Lamp(d[0], d[1], d[2], 1, 0.9, 0.8, 0.01)), 0.05, 0.05, 0.05);
    }

    private static org.treps.track.PinholeCamera.Ray ray(CameraPose pose, Vec p) {
        Vec o = new Vec(pose.xM(), pose.yM(), pose.zM());
        return new org.treps.track.PinholeCamera.Ray(o, p.minus(o).unit());
    }

    static double degrees(Vec truth, RoomLight.Lamp l) {
        Vec t = truth.unit();
        return Math.toDegrees(Math.acos(Math.min(1, t.x() * l.x() + t.y() * l.y() + t.z() * l.z())));
    }

    private static double percentile(List<Double> v, double q) {
        double[] s = v.stream().mapToDouble(Double::doubleValue).toArray();
        Arrays.sort(s);
        return s[(int) Math.min(s.length - 1, Math.floor(q * s.length))];
    }
}
