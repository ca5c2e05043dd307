package org.treps.track.roomlight;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.treps.model.RoomLight;

/**
 * Several cameras' room light as one (docs/room-light.md, "Several cameras"): each camera's lamps are already in the
 * screen frame ({@link RoomLightEstimator#measure(org.opencv.core.Mat, double, org.treps.model.CameraPose)}); a lamp
 * two cameras both see counts once, and the strongest {@link RoomLight#MAX_LAMPS} are kept. Pure, stateless.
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
     * One estimate from the cameras' own ({@code perCamera}, one per camera that has one, none null). One camera's
     * comes back as it is. Otherwise, strongest first, each lamp joins the nearest merged lamp within
     * {@link #SAME_LAMP_DEGREES} that no lamp of its own camera is in yet (one camera's regions are distinct lamps),
     * else it is a lamp of its own. A merged lamp's direction and colour are its views' strength-weighted means, its
     * strength the strongest view's (a lamp cut by one frame's edge is under-read there, not brighter where both see
     * it whole). Lamps under {@link RoomLightEstimator#MIN_SHARE} of the strongest are dropped, as in one frame; the
     * ambient is the cameras' mean.
     */
    public static RoomLight merge(List<RoomLight> perCamera) {
        if (perCamera.isEmpty()) return RoomLight.DARK;
        if (perCamera.size() == 1) return perCamera.get(0);
        List<Seen> all = new ArrayList<>();
        for (int c = 0; c < perCamera.size(); c++) for (RoomLight.Lamp l : perCamera.get(c).lamps()) all.add(new Seen(c, l));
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
        List<RoomLight.Lamp> lamps = new ArrayList<>();
        for (Group g : groups) lamps.add(g.lamp());
        double strongest = lamps.stream().mapToDouble(RoomLight.Lamp::strength).max().orElse(0);
        lamps.removeIf(l -> l.strength() < RoomLightEstimator.MIN_SHARE * strongest);
        double r = 0, gr = 0, b = 0;
        for (RoomLight e : perCamera) {
            r += e.ambientRed();
            gr += e.ambientGreen();
            b += e.ambientBlue();
        }
        int n = perCamera.size();
        return new RoomLight(lamps, r / n, gr / n, b / n);   // sorts by strength and keeps the strongest MAX_LAMPS
    }

    private record Seen(int camera, RoomLight.Lamp lamp) {}

    /** One lamp's views, from different cameras; matched by its strongest view's direction, which cannot drift. */
    private static final class Group {
        final RoomLight.Lamp first;
        final List<Integer> cameras = new ArrayList<>();
        double x, y, z, red, green, blue, strength;

        Group(RoomLight.Lamp first) { this.first = first; }

        void add(Seen s) {
            RoomLight.Lamp l = s.lamp;
            cameras.add(s.camera);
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

        RoomLight.Lamp lamp() {
            double max = Math.max(red, Math.max(green, blue));
            return new RoomLight.Lamp(x, y, z, red / max, green / max, blue / max, strength);
        }
    }
}
