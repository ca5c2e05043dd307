package org.treps.track.roomlight;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.treps.model.CameraPose;
import org.treps.model.RoomLight;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.Triangulation;
import org.treps.track.WindowEye.Vec;

/**
 * Several cameras' room light as one (docs/room-light.md, "Several cameras"): each camera's lamps are already in the
 * screen frame ({@link RoomLightEstimator#measure(org.opencv.core.Mat, double, org.treps.model.CameraPose)}); a lamp
 * two cameras both see counts once, triangulated where the cameras' poses are known, and the strongest
 * {@link RoomLight#MAX_LAMPS} are kept. Pure, stateless.
 */
public final class RoomLightMerge {
    /**
     * Two cameras' lamps this close are one lamp. The estimator places a pixel to under 0.1 degrees
     * (RoomLightEstimatorTest), but it cannot see depth and puts every lamp {@link RoomLightEstimator#LAMP_DISTANCE_M}
     * from its camera: two cameras b apart then disagree about a lamp D away by about b·|1/D − 1/3| radians, 4.3
     * degrees for the documented rig's neighbours (0.45 m apart) at 2 m, 6 at 10 m, 7.5 at 1.6 m. It is also the
     * smoother's same-lamp angle ({@link RoomLightSmoother#MATCH_DEGREES}): two lamps closer than that are one lamp to
     * it whichever camera saw them, so merging them loses nothing the estimate could keep.
     */
    public static final double SAME_LAMP_DEGREES = RoomLightSmoother.MATCH_DEGREES;

    private RoomLightMerge() {}

    /**
     * Two views' rays closer than this (degrees) are taken as parallel: the lamp is too far for the rig's baseline to
     * place it (for cameras 0.45 m apart, beyond about 100 m) and its depth is mostly noise. 2.5 times the estimator's
     * pixel accuracy (0.1°); above it even a depth off by half moves the direction from the canvas centre far less
     * than the 3 m guess does.
     */
    static final double MIN_PARALLAX_DEGREES = 0.25;
    /** Cameras closer than this (metres) have no baseline to triangulate from. */
    static final double MIN_BASELINE_M = 0.05;
    /**
     * A triangulated point further than this (degrees, as its camera sees it) from any view's ray is not where those
     * views meet: two lamps taken for one, or a lamp one frame's edge cuts (its centre read off). Ten times the
     * estimator's pixel accuracy.
     */
    static final double MAX_MISS_DEGREES = 1.0;

    /**
     * One camera's estimate: its index in the rig (what the CSV names), its pose (null where unknown: never
     * triangulated), and its lamps in the screen frame.
     */
    public record View(int camera, CameraPose pose, RoomLight light) {}

    /**
     * A merged lamp and how it was found.
     *
     * @param cameras   the cameras that saw it, in ascending order
     * @param distanceM how far from the canvas centre the views' rays meet (metres), when they were triangulated; NaN
     *                  when its direction is the views' mean (one camera, rays near parallel, or a point that fails a check)
     */
    public record MergedLamp(RoomLight.Lamp lamp, List<Integer> cameras, double distanceM) {
        public MergedLamp { cameras = List.copyOf(cameras); }

        public boolean triangulated() { return !Double.isNaN(distanceM); }
    }

    /** The merged estimate and, lamp for lamp in its order, how each was found. */
    public record Merged(RoomLight light, List<MergedLamp> lamps) {
        public Merged { lamps = List.copyOf(lamps); }
    }

    /**
     * One estimate from the cameras' own ({@code perCamera}, one per camera that has one, none null), by direction
     * alone. One camera's comes back as it is. Otherwise, strongest first, each lamp joins the nearest merged lamp
     * within {@link #SAME_LAMP_DEGREES} that no lamp of its own camera is in yet (one camera's regions are distinct
     * lamps), else it is a lamp of its own. A merged lamp's direction and colour are its views' strength-weighted
     * means, its strength the strongest view's (a lamp cut by one frame's edge is under-read there, not brighter where
     * both see it whole). Lamps under {@link RoomLightEstimator#MIN_SHARE} of the strongest are dropped, as in one
     * frame; the ambient is the cameras' mean.
     */
    public static RoomLight merge(List<RoomLight> perCamera) {
        if (perCamera.size() == 1) return perCamera.get(0);
        List<View> views = new ArrayList<>();
        for (int c = 0; c < perCamera.size(); c++) views.add(new View(c, null, perCamera.get(c)));
        return merge(views, false).light();
    }

    /**
     * {@link #merge(List)} of cameras at known poses ({@code views}, none null, each camera once), where a lamp two or
     * more cameras at different places see is triangulated: the point nearest to their rays
     * ({@link Triangulation#nearest}), its direction taken from the canvas centre, which removes the depth guess's
     * error (the views' parallax). The rays must not be near parallel ({@link #MIN_PARALLAX_DEGREES}, cameras at least
     * {@link #MIN_BASELINE_M} apart), and the point must lie in front of every camera, on the room's side of the screen
     * plane and within {@link #MAX_MISS_DEGREES} of every ray; otherwise the lamp keeps the views' mean direction. One
     * view's estimate comes back as it is.
     */
    public static Merged mergeAtPoses(List<View> views) { return merge(views, true); }

    private static Merged merge(List<View> views, boolean triangulate) {
        if (views.isEmpty()) return new Merged(RoomLight.DARK, List.of());
        if (views.size() == 1) {
            View v = views.get(0);
            List<MergedLamp> lamps = new ArrayList<>();
            for (RoomLight.Lamp l : v.light().lamps()) lamps.add(new MergedLamp(l, List.of(v.camera()), Double.NaN));
            return new Merged(v.light(), lamps);
        }
        List<Seen> all = new ArrayList<>();
        for (View v : views) for (RoomLight.Lamp l : v.light().lamps()) all.add(new Seen(v.camera(), v.pose(), l));
        all.sort(Comparator.comparingDouble((Seen s) -> s.lamp.strength()).reversed());
        List<Group> groups = new ArrayList<>();
        for (Seen s : all) {
            Group best = null;
            double bestAngle = SAME_LAMP_DEGREES;
            for (Group g : groups) {
                if (g.cameras.contains(s.camera)) continue;
                double angle = s.lamp.degreesTo(g.first);
                if (angle <= bestAngle) {
                    best = g;
                    bestAngle = angle;
                }
            }
            if (best == null) groups.add(best = new Group(s.lamp));
            best.add(s);
        }
        List<MergedLamp> lamps = new ArrayList<>();
        for (Group g : groups) lamps.add(g.merged(triangulate));
        double strongest = lamps.stream().mapToDouble(m -> m.lamp().strength()).max().orElse(0);
        lamps.removeIf(m -> m.lamp().strength() < RoomLightEstimator.MIN_SHARE * strongest);
        // RoomLight's own order (strongest first, a stable sort) and limit, so that the two lists stay lamp for lamp
        lamps = lamps.stream().sorted(Comparator.comparingDouble((MergedLamp m) -> m.lamp().strength()).reversed())
                .limit(RoomLight.MAX_LAMPS).toList();
        double r = 0, gr = 0, b = 0;
        for (View v : views) {
            r += v.light().ambientRed();
            gr += v.light().ambientGreen();
            b += v.light().ambientBlue();
        }
        int n = views.size();
        return new Merged(new RoomLight(lamps.stream().map(MergedLamp::lamp).toList(), r / n, gr / n, b / n), lamps);
    }

    /**
     * Where the views' rays meet, or null when they do not say: fewer than two views at known poses, the cameras too
     * close together or the rays near parallel, or a point behind a camera, behind the screen plane or off a ray.
     */
    static Vec triangulate(List<Seen> views) {
        List<Ray> rays = new ArrayList<>();
        for (Seen s : views) {
            if (s.pose == null) return null;
            double[] d = RoomLightEstimator.fromCamera(s.lamp, s.pose);
            rays.add(new Ray(new Vec(s.pose.xM(), s.pose.yM(), s.pose.zM()), new Vec(d[0], d[1], d[2]).unit()));
        }
        if (rays.size() < 2) return null;
        double baseline = 0, parallax = 0;
        for (Ray a : rays)
            for (Ray b : rays) {
                baseline = Math.max(baseline, a.origin().distance(b.origin()));
                parallax = Math.max(parallax, degrees(a.direction(), b.direction()));
            }
        if (baseline < MIN_BASELINE_M || parallax < MIN_PARALLAX_DEGREES) return null;
        Triangulation.Result t = Triangulation.nearest(rays);
        if (t == null || !(t.point().z() > 0)) return null;
        for (Ray r : rays) {
            Vec towards = t.point().minus(r.origin());
            if (!(towards.dot(r.direction()) > 0) || degrees(towards.unit(), r.direction()) > MAX_MISS_DEGREES) return null;
        }
        return t.point();
    }

    private static double degrees(Vec a, Vec b) { return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, a.dot(b))))); }

    record Seen(int camera, CameraPose pose, RoomLight.Lamp lamp) {}

    /** One lamp's views, from different cameras; matched by its strongest view's direction, which cannot drift. */
    private static final class Group {
        final RoomLight.Lamp first;
        final List<Integer> cameras = new ArrayList<>();
        final List<Seen> views = new ArrayList<>();
        double x, y, z, red, green, blue, strength;

        Group(RoomLight.Lamp first) { this.first = first; }

        void add(Seen s) {
            RoomLight.Lamp l = s.lamp;
            cameras.add(s.camera);
            views.add(s);
            // a lamp of no strength still has a direction: weigh it a little rather than not at all
            double w = Math.max(l.strength(), 1e-12);
            x += w * l.x();
            y += w * l.y();
            z += w * l.z();
            red += w * l.red();
            green += w * l.green();
            blue += w * l.blue();
            strength = Math.max(strength, l.strength());
        }

        MergedLamp merged(boolean triangulate) {
            double max = Math.max(red, Math.max(green, blue));
            Vec p = triangulate && views.size() > 1 ? triangulate(views) : null;
            List<Integer> seenBy = cameras.stream().sorted().toList();
            if (p == null) return new MergedLamp(new RoomLight.Lamp(x, y, z, red / max, green / max, blue / max, strength), seenBy, Double.NaN);
            // the canvas centre is the screen frame's origin
            return new MergedLamp(new RoomLight.Lamp(p.x(), p.y(), p.z(), red / max, green / max, blue / max, strength), seenBy, p.length());
        }
    }
}
