package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.treps.track.WindowEye.Vec;

/**
 * Which sightings of one moment are one eye. Each sighting goes to the visitor whose predicted eye its ray passes
 * nearest (within {@value #GATE_M} m, more for a visitor unseen for a while, and at a face-size depth within
 * {@value #DEPTH_RATIO} times the prediction's), at most one per camera and visitor. Sightings left over are paired
 * across cameras when their rays meet (the residual check: within {@value #RESIDUAL_M} m plus {@value #RESIDUAL_PER_M}
 * of the distance) at a point both face sizes agree with, so that two visitors seen by two cameras are not merged; what
 * is still left is a new visitor seen by one camera.
 */
final class SightingAssociation {
    /** A sighting belongs to a visitor whose predicted eye lies within this of its ray... */
    static final double GATE_M = 0.25;
    /**
     * ...widened, for a visitor no camera has seen for a while, by how far a walker can leave the straight line the
     * prediction extrapolates: half this (m/s^2, a walker stopping or turning) times the time unseen squared, 12 cm
     * after 0.4 s (a head turned away). Without it a visitor who stopped while unseen came back as a new one, without
     * the face scale triangulation had taught (VisitorFusionGapTest; the walk-up replay at 640x360: 71 % of the walk
     * within 5 cm against 91 %).
     */
    static final double WALKER_TURN_MPS2 = 1.5;
    /** ...at a face-size depth within this factor of the prediction's depth (face sizes vary, but not threefold). */
    static final double DEPTH_RATIO = 1.6;
    /** Rays of one eye meet within the detector's noise: this much... */
    static final double RESIDUAL_M = 0.04;
    /** ...plus this fraction of the eye's distance from the cameras (a pixel's width grows with distance). */
    static final double RESIDUAL_PER_M = 0.015;

    private SightingAssociation() {}

    /**
     * @param sightings every camera's sightings of this moment, by camera
     * @param age       how long before {@code now} each sighting's frame was taken, seconds
     */
    static List<EyeMeasurement> associate(List<Sighting> sightings, Map<Sighting, Double> age, List<FusedVisitor> visitors, double now) {
        record Link(Sighting s, FusedVisitor v, double miss) {}
        List<Link> links = new ArrayList<>();
        for (Sighting s : sightings)
            for (FusedVisitor v : visitors) {
                double at = now - age.get(s), unseen = Math.max(0, at - v.lastSeen);
                Vec p = v.predicted(at);
                double miss = s.ray().distance(p);
                double gate = GATE_M + 0.5 * WALKER_TURN_MPS2 * unseen * unseen;
                if (miss <= gate && depthAgrees(s, s.lens().depth(p), v.scale.value())) links.add(new Link(s, v, miss));
            }
        links.sort(Comparator.comparingDouble(Link::miss));
        Map<FusedVisitor, EyeMeasurement> byVisitor = new HashMap<>();
        List<Sighting> used = new ArrayList<>();
        for (Link l : links) {
            if (used.contains(l.s)) continue;
            EyeMeasurement m = byVisitor.get(l.v);
            if (m != null && m.sightings.stream().anyMatch(o -> o.camera() == l.s.camera())) continue;
            if (m == null) {
                m = new EyeMeasurement();
                m.visitor = l.v;
                byVisitor.put(l.v, m);
            }
            m.add(l.s, l.s.ray().shifted(l.v.velocity().times(age.get(l.s))));
            used.add(l.s);
        }
        List<EyeMeasurement> out = new ArrayList<>(byVisitor.values());
        out.sort(Comparator.comparingInt(m -> m.visitor.id));
        List<Sighting> left = new ArrayList<>(sightings);
        left.removeAll(used);
        // leftovers: the best-meeting pair first, each sighting in one pair at most
        record Pair(Sighting a, Sighting b, Triangulation.Result r) {}
        List<Pair> pairs = new ArrayList<>();
        for (int i = 0; i < left.size(); i++)
            for (int j = i + 1; j < left.size(); j++) {
                Sighting a = left.get(i), b = left.get(j);
                if (a.camera() == b.camera()) continue;
                Triangulation.Result r = Triangulation.nearest(List.of(a.ray(), b.ray()));
                if (r != null && agrees(List.of(a, b), r, 1)) pairs.add(new Pair(a, b, r));
            }
        pairs.sort(Comparator.comparingDouble(p -> p.r.residual()));
        List<Sighting> paired = new ArrayList<>();
        for (Pair p : pairs) {
            if (paired.contains(p.a) || paired.contains(p.b)) continue;
            EyeMeasurement m = new EyeMeasurement();
            m.add(p.a, p.a.ray());
            m.add(p.b, p.b.ray());
            out.add(m);
            paired.add(p.a);
            paired.add(p.b);
        }
        for (Sighting s : left) {
            if (paired.contains(s)) continue;
            EyeMeasurement m = new EyeMeasurement();
            m.add(s, s.ray());
            out.add(m);
        }
        return out;
    }

    /**
     * Whether rays meet at {@code r} closely enough for one eye, in front of each camera, at a depth each face's size
     * (times {@code scale}) agrees with.
     */
    static boolean agrees(List<Sighting> sightings, Triangulation.Result r, double scale) {
        double far = 0;
        for (Sighting s : sightings) {
            if (!depthAgrees(s, s.lens().depth(r.point()), scale)) return false;
            far = Math.max(far, r.point().distance(s.lens().origin()));
        }
        return r.residual() <= RESIDUAL_M + RESIDUAL_PER_M * far;
    }

    private static boolean depthAgrees(Sighting s, double depth, double scale) {
        double faceDepth = s.faceDepthM() * scale;
        return depth > 0 && depth / faceDepth < DEPTH_RATIO && faceDepth / depth < DEPTH_RATIO;
    }
}
