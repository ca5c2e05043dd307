package org.treps.track;

import java.util.ArrayList;
import java.util.List;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/**
 * Where a measurement puts the eye. Two or more rays: their nearest point, when they meet at a depth the faces' sizes
 * agree with (else the faces are mismatched and the ray nearest the visitor's prediction is kept). One ray fixes the
 * direction to within a pixel, but its face-size depth is noisy (a 20 px face's size wobbles by 3-4 % a frame) and
 * biased (faces differ): a known visitor's range along it is carried on by a {@link RangeFilter} and pulled towards the
 * face-size range, times what triangulation taught of this face ({@link FaceScale}), as much as the face's width in
 * pixels can be trusted.
 * <p>
 * A face the frame's edge cuts (its box within {@value #EDGE_MARGIN} of its width of the edge: walking into or out of a
 * field) has a box, and so a size, that cannot be trusted: where another camera sees the face whole the cut one is left
 * out; where it is the only one its ray places the eye at the range the filter carries on, without its size.
 */
final class EyePlacement {
    /** A face box nearer than this many of its widths to the frame's edge counts as cut by it. */
    static final double EDGE_MARGIN = 0.25;
    /**
     * A face's width is measured to about this many pixels, so a 20 px face's range is trusted to 7.5 % a frame and a 46
     * px face's to 3 % (a fixed gain trusted a small face's wobble as much as a large face's).
     */
    static final double FACE_WIDTH_NOISE_PX = 1.5;
    /**
     * How well a triangulated eye's range is known when one camera carries it on (metres), and its rate (m/s): the
     * velocity is the measured points' derivative low-passed at 1 Hz, which lags a walker's change of speed (about 1
     * m/s^2) by 1/(2 pi) s, some 0.16 m/s, besides its noise (about 0.08 m/s from points good to 1.5 cm). (0.1 m/s until
     * 2026-12-24, which trusted a lagging rate: on the arc replay a range run 10 cm past the turn of the walk.)
     */
    static final double TRIANGULATED_RANGE_SD_M = 0.02, CARRIED_RATE_SD_MPS = 0.2;
    /** A new visitor's range speed is unknown up to a walk's. */
    static final double NEW_RATE_SD_MPS = RangeFilter.WALK_SPEED_MPS / 2;

    private EyePlacement() {}

    static void place(EyeMeasurement m, double now) {
        FusedVisitor v = m.visitor;
        double scale = v == null ? 1 : v.scale.value();
        dropCutFaces(m);
        if (m.sightings.size() >= 2) {
            Triangulation.Result r = Triangulation.nearest(m.rays);
            if (r != null && SightingAssociation.agrees(m.sightings, r, scale)) {
                m.point = r.point();
                m.residual = r.residual();
                m.triangulated = true;
                if (v != null) v.range.stop();
                return;
            }
            // mismatched faces: keep the sighting nearest to where the visitor was expected (or the first camera's)
            int keep = 0;
            if (v != null)
                for (int i = 1; i < m.rays.size(); i++) if (m.rays.get(i).distance(v.raw) < m.rays.get(keep).distance(v.raw)) keep = i;
            m.keep(List.of(keep));
        }
        Sighting s = m.sightings.get(0);
        Ray ray = m.rays.get(0);
        double faceRange = s.faceDepthM() * scale / ray.direction().dot(s.lens().forward());
        double sd = faceRange * FACE_WIDTH_NOISE_PX / Math.max(1, s.face().width());
        if (v == null) {
            m.point = ray.at(faceRange);
            m.rangeSd = sd;
            return;
        }
        double dt = now - v.lastSeen;
        if (dt > FacePicker.OWNER_GONE_SECONDS) {
            // back after a while: where they were says little of where they are
            v.range.start(s.camera(), faceRange, 0, sd, NEW_RATE_SD_MPS);
            m.point = ray.at(faceRange);
            return;
        }
        if (v.range.camera() != s.camera()) {
            // carried on from where the visitor was last placed (triangulated, or by another camera) and how they were moving
            double from = along(ray, v.raw), rate = v.velocity().dot(ray.direction());
            if (v.range.camera() < 0) v.range.start(s.camera(), from, rate, TRIANGULATED_RANGE_SD_M, CARRIED_RATE_SD_MPS);
            else v.range.switchTo(s.camera(), from, rate);
        }
        if (dt > 0) {
            if (cut(s)) v.range.predict(dt);
            else v.range.update(dt, faceRange, sd);
        }
        m.point = ray.at(v.range.range());
    }

    /**
     * With another camera seeing the visitor whole, a face the edge cuts is left out of the triangulation. Its eye
     * keypoints are mostly as good as a whole face's, and using its ray was tried on 2026-12-24: on the arc replay its
     * one such frame (143) moved the triangulated eye 4.4 cm off (the whole face's ray alone and the range filter: 3.8
     * cm), and 74 % of the arc was within 5 cm against 75 % without.
     */
    private static void dropCutFaces(EyeMeasurement m) {
        if (m.sightings.size() < 2) return;
        List<Integer> whole = new ArrayList<>();
        for (int i = 0; i < m.sightings.size(); i++) if (!cut(m.sightings.get(i))) whole.add(i);
        if (!whole.isEmpty() && whole.size() < m.sightings.size()) m.keep(whole);
    }

    static boolean cut(Sighting s) {
        Box b = s.face();
        double margin = EDGE_MARGIN * b.width();
        return b.x() < margin || b.y() < margin || b.x() + b.width() > s.lens().width() - margin || b.y() + b.height() > s.lens().height() - margin;
    }

    /** The distance along {@code ray} of the point nearest {@code p}. */
    static double along(Ray ray, Vec p) { return p.minus(ray.origin()).dot(ray.direction()); }
}
