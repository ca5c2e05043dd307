package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.treps.model.CameraSettings;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/**
 * Fuses the faces several cameras see into visitors in the screen frame, and chooses the one who owns the view.
 * Deterministic for a given sequence of views; not thread-safe (the {@link FusedTracker} calls it under a lock).
 * <ol>
 * <li>Each camera's latest view is used while it is at most {@value #STALE_PERIODS} frame periods older than the
 *     newest; within half a period it is paired as if taken at the same moment, an older one is brought forward by the
 *     visitor's velocity (the One Euro filter's derivative) rather than waited for.</li>
 * <li>Each sighting goes to the visitor whose predicted eye its ray passes nearest (within {@value #GATE_M} m, and at a
 *     face-size depth within {@value #DEPTH_RATIO} times the prediction's), at most one per camera and visitor.
 *     Sightings left over are paired across cameras when their rays meet (residual check) at a point both face sizes
 *     agree with; what is still left is a new visitor seen by one camera.</li>
 * <li>A visitor seen by two or more cameras is triangulated (the rays' nearest point); rays that miss it by more
 *     than {@value #RESIDUAL_M} m plus {@value #RESIDUAL_PER_M} of the distance are mismatched faces, and only the
 *     sighting nearest the prediction is kept. One seen by a single camera is placed along its ray at the depth the
 *     face's size gives, scaled by what triangulation taught about this visitor's face (children, hats).</li>
 * <li>When the cameras that see a visitor change (walking out of one field into another), the step between the old
 *     and the new estimate is blended away over at {@value #BLEND_MPS} m/s instead of jumping; then the One Euro filter
 *     smooths the eye.</li>
 * <li>The ownership rules of {@link FacePicker} apply to the fused visitors: the owner keeps the view while any camera
 *     sees them; another takes over when clearly nearer ({@link FacePicker#CLEARLY_LARGER} times) for
 *     {@link FacePicker#TAKE_OVER_SECONDS} s after having moved, or when the owner has been gone for
 *     {@link FacePicker#OWNER_GONE_SECONDS} s. A visitor has moved, as in the picker, once one camera's face box of
 *     them has drifted beyond the detector's noise ({@link BoxDrift}: the same jitter whatever the camera), and one
 *     never seen to move is scenery after {@link FacePicker#SCENERY_SECONDS} s.</li>
 * </ol>
 */
public final class VisitorFusion {
    /** Where the eye rests without a visitor: straight in front of the screen centre, one metre out. */
    public static final Vec REST = new Vec(0, 0, 1.0);
    /** A view older than this many frame periods is stale: its camera does not count at this moment. */
    static final double STALE_PERIODS = 1.5;
    /** The frame period assumed until a camera has delivered two frames. */
    static final double DEFAULT_PERIOD_SECONDS = 1 / 30.0;
    /** A sighting belongs to a visitor whose predicted eye lies within this of its ray... */
    static final double GATE_M = 0.25;
    /** ...at a face-size depth within this factor of the prediction's depth (face sizes vary, but not threefold). */
    static final double DEPTH_RATIO = 1.6;
    /** Rays of one eye meet within the detector's noise: this much... */
    static final double RESIDUAL_M = 0.04;
    /** ...plus this fraction of the eye's distance from the cameras (a pixel's width grows with distance). */
    static final double RESIDUAL_PER_M = 0.015;
    /** A face box nearer than this many of its widths to the frame's edge counts as cut by it. */
    static final double EDGE_MARGIN = 0.25;
    /** The step at a change of cameras fades out at this speed (1 cm a frame at 30 Hz). */
    static final double BLEND_MPS = 0.5;
    /**
     * Seen by one camera, a known visitor's range along the ray is a constant-speed Kalman filter over the face-size
     * ranges: a face width is measured to about this many pixels, so a 20 px face's range is good to 5 % a frame and a
     * 46 px face's to 2 %, and the filter trusts each frame that much (a fixed gain trusted a small face's wobble as
     * much as a large face's, and its rate term turned one noisy frame into 10 cm for a quarter of a second).
     */
    static final double FACE_WIDTH_NOISE_PX = 1.5;
    /** The range's change of speed a walking visitor makes, as white-noise acceleration (m/s^2 over a second). */
    static final double WALK_ACCELERATION = 1.0;
    /** How well a triangulated eye's range is known when one camera carries it on (metres), and its rate (m/s). */
    static final double TRIANGULATED_RANGE_SD_M = 0.02, CARRIED_RATE_SD_MPS = 0.1;
    /** A face-size range further than this many standard deviations from the prediction counts only that far (a blink, a cut face). */
    static final double SINGLE_OUTLIER_SD = 3;
    /** How fast the learnt face scale follows triangulation (time constant, s). */
    static final double SCALE_SECONDS = 0.4;
    /** One Euro filter on the fused eye: cutoff at rest (Hz) and its rise per m/s: a still head is steady, a walk lags little. */
    static final double MIN_CUTOFF_HZ = 1.0, BETA_PER_MPS = 16.0;

    private final CameraSettings settings;
    private final Map<Integer, CameraView> latest = new HashMap<>();
    private final Map<Integer, Double> periods = new HashMap<>();
    private final List<Visitor> visitors = new ArrayList<>();
    private int nextId;
    private Visitor owner;
    private Visitor challenger;
    private double challengerSince, challengerSeen;
    private Vec lastEye = REST, heldEye = REST;
    private double lostAt = Double.NaN;

    /** One visitor followed in 3-D. */
    private static final class Visitor {
        final int id;
        final double firstSeen;
        /** Each camera's face boxes of this visitor, for the drift test (a camera's pixels carry the detector's noise). */
        final Map<Integer, BoxDrift> drift = new HashMap<>();
        final OneEuroFilter3 filter = new OneEuroFilter3(MIN_CUTOFF_HZ, BETA_PER_MPS);
        Vec raw, blended, offset = Vec.ZERO;
        double lastSeen;
        TreeSet<Integer> cameras = new TreeSet<>();
        /** Each camera's learnt ratio of true to face-size depth for this visitor (absent until triangulated). */
        final Map<Integer, Double> scales = new HashMap<>();
        boolean moved;
        /** Seen by one camera: the eye's range along that camera's ray and its rate; rangeCamera -1 when not. */
        int rangeCamera = -1;
        double range, rangeRate;
        /** The range's and rate's covariance (Kalman), NaN until a first single-camera estimate. */
        double pRR = Double.NaN, pRV, pVV;

        double meanScale() {
            return scales.isEmpty() ? 1 : scales.values().stream().mapToDouble(Double::doubleValue).average().orElse(1);
        }

        double scale(int camera) { return scales.getOrDefault(camera, meanScale()); }

        Visitor(int id, Vec p, double seconds) {
            this.id = id;
            raw = blended = p;
            firstSeen = lastSeen = seconds;
        }

        Vec predicted(double seconds) {
            return raw.plus(filter.velocity().times(Math.max(0, seconds - lastSeen)));
        }

        boolean scenery() { return !moved && lastSeen - firstSeen >= FacePicker.SCENERY_SECONDS - 1e-9; }
    }

    /** A group of sightings (at most one per camera) taken to be one eye, and where they put it. */
    private static final class Measurement {
        final List<Sighting> sightings = new ArrayList<>();
        final List<Ray> rays = new ArrayList<>();
        Visitor visitor;
        Vec point;
        double residual = Double.NaN;

        void add(Sighting s, Ray shifted) {
            sightings.add(s);
            rays.add(shifted);
        }
    }

    /** @param settings the hold and ease times after the owner is lost */
    public VisitorFusion(CameraSettings settings) {
        this.settings = settings;
    }

    /** Takes one camera's new view and fuses every camera's latest at its time. */
    public FusedEvent update(CameraView view) {
        CameraView before = latest.put(view.camera(), view);
        if (before != null && view.timestampNanos() > before.timestampNanos())
            periods.put(view.camera(), Math.min(1.0, (view.timestampNanos() - before.timestampNanos()) / 1e9));
        return fuse(view.timestampNanos(), view.frameIndex());
    }

    /** Takes views of one moment from several cameras (a replay's frames of one index) and fuses them once. */
    public FusedEvent update(List<CameraView> views) {
        long newest = Long.MIN_VALUE;
        int index = -1;
        for (CameraView v : views) {
            CameraView before = latest.put(v.camera(), v);
            if (before != null && v.timestampNanos() > before.timestampNanos())
                periods.put(v.camera(), Math.min(1.0, (v.timestampNanos() - before.timestampNanos()) / 1e9));
            if (v.timestampNanos() > newest) {
                newest = v.timestampNanos();
                index = v.frameIndex();
            }
        }
        return fuse(newest, index);
    }

    /** Forgets every visitor and view (a new session on a new clock). */
    public void reset() {
        latest.clear();
        periods.clear();
        visitors.clear();
        owner = challenger = null;
        lastEye = heldEye = REST;
        lostAt = Double.NaN;
    }

    /** The box the owner was seen in by {@code camera} at the last fusion, or null (for the tiled detector to follow). */
    public Box ownerBox(int camera) {
        if (owner == null) return null;
        CameraView v = latest.get(camera);
        if (v == null) return null;
        Box best = null;
        double d = GATE_M;
        for (Sighting s : v.sightings()) {
            double miss = s.ray().distance(owner.raw);
            if (miss < d) {
                d = miss;
                best = s.face();
            }
        }
        return best;
    }

    private FusedEvent fuse(long nowNanos, int frameIndex) {
        double now = nowNanos / 1e9;
        visitors.removeIf(v -> now - v.lastSeen > FacePicker.FORGET_SECONDS);
        double millis = 0;
        List<Sighting> sightings = new ArrayList<>();
        Map<Sighting, Double> age = new HashMap<>();
        for (CameraView v : latest.values()) {
            double a = now - v.seconds();
            if (a > STALE_PERIODS * periods.getOrDefault(v.camera(), DEFAULT_PERIOD_SECONDS) + 1e-6 || a < -1e-6) continue;
            millis = Math.max(millis, v.detectionMillis());
            for (Sighting s : v.sightings()) {
                sightings.add(s);
                age.put(s, a);
            }
        }
        sightings.sort(Comparator.comparingInt(Sighting::camera));
        List<Measurement> measurements = associate(sightings, age, now);
        for (Measurement m : measurements) place(m, now);
        List<Visitor> seen = new ArrayList<>();
        for (Measurement m : measurements) {
            if (m.point == null) continue;
            if (m.visitor == null) {
                m.visitor = new Visitor(nextId++, m.point, now);
                visitors.add(m.visitor);
            }
            update(m.visitor, m, now);
            seen.add(m.visitor);
        }
        Visitor chosen = pick(seen, now);
        Measurement ownMeasurement = measurements.stream().filter(m -> m.visitor == chosen && chosen != null).findFirst().orElse(null);
        return event(chosen, ownMeasurement, seen.size(), now, nowNanos, frameIndex, millis);
    }

    /** Sightings to visitors (nearest ray first), then leftovers paired across cameras, then each alone. */
    private List<Measurement> associate(List<Sighting> sightings, Map<Sighting, Double> age, double now) {
        record Link(Sighting s, Visitor v, double miss) {}
        List<Link> links = new ArrayList<>();
        for (Sighting s : sightings)
            for (Visitor v : visitors) {
                Vec p = v.predicted(now - age.get(s));
                double miss = s.ray().distance(p);
                double depth = s.lens().depth(p), faceDepth = s.faceDepthM() * v.scale(s.camera());
                if (miss <= GATE_M && depth > 0 && depth / faceDepth < DEPTH_RATIO && faceDepth / depth < DEPTH_RATIO)
                    links.add(new Link(s, v, miss));
            }
        links.sort(Comparator.comparingDouble(Link::miss));
        Map<Visitor, Measurement> byVisitor = new HashMap<>();
        List<Sighting> used = new ArrayList<>();
        for (Link l : links) {
            if (used.contains(l.s)) continue;
            Measurement m = byVisitor.get(l.v);
            if (m != null && m.sightings.stream().anyMatch(o -> o.camera() == l.s.camera())) continue;
            if (m == null) {
                m = new Measurement();
                m.visitor = l.v;
                byVisitor.put(l.v, m);
            }
            m.add(l.s, l.s.ray().shifted(l.v.filter.velocity().times(age.get(l.s))));
            used.add(l.s);
        }
        List<Measurement> out = new ArrayList<>(byVisitor.values());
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
            Measurement m = new Measurement();
            m.add(p.a, p.a.ray());
            m.add(p.b, p.b.ray());
            out.add(m);
            paired.add(p.a);
            paired.add(p.b);
        }
        for (Sighting s : left) {
            if (paired.contains(s)) continue;
            Measurement m = new Measurement();
            m.add(s, s.ray());
            out.add(m);
        }
        return out;
    }

    /**
     * Whether rays meet at {@code r} closely enough for one eye, in front of each camera, at a depth each face's size
     * (times {@code scale}) agrees with.
     */
    private static boolean agrees(List<Sighting> sightings, Triangulation.Result r, double scale) {
        double far = 0;
        for (Sighting s : sightings) {
            double depth = s.lens().depth(r.point()), faceDepth = s.faceDepthM() * scale;
            if (!(depth > 0) || depth / faceDepth > DEPTH_RATIO || faceDepth / depth > DEPTH_RATIO) return false;
            far = Math.max(far, r.point().distance(s.lens().origin()));
        }
        return r.residual() <= RESIDUAL_M + RESIDUAL_PER_M * far;
    }

    /**
     * Where a measurement puts the eye: triangulated, or along its one ray. One ray fixes the direction to within a
     * pixel but its face-size depth is noisy (a pupil spacing of 10 px wobbles by a pixel) and biased (faces differ), so
     * a known visitor's depth along the ray is carried on from where they were heading, and pulled towards the
     * face-size depth (times what triangulation learnt of this camera's view of this face) as much as that face's size
     * in pixels can be trusted (a Kalman filter on the range).
     */
    private static void place(Measurement m, double now) {
        dropCutFaces(m);
        if (m.sightings.size() >= 2) {
            Triangulation.Result r = Triangulation.nearest(m.rays);
            if (r != null && agrees(m.sightings, r, m.visitor == null ? 1 : m.visitor.meanScale())) {
                m.point = r.point();
                m.residual = r.residual();
                if (m.visitor != null) m.visitor.rangeCamera = -1;
                return;
            }
            // mismatched faces: keep the sighting nearest to where the visitor was expected (or the first camera's)
            int keep = 0;
            if (m.visitor != null) {
                Vec p = m.visitor.raw;
                for (int i = 1; i < m.rays.size(); i++) if (m.rays.get(i).distance(p) < m.rays.get(keep).distance(p)) keep = i;
            }
            Sighting s = m.sightings.get(keep);
            Ray ray = m.rays.get(keep);
            m.sightings.clear();
            m.rays.clear();
            m.add(s, ray);
        }
        Sighting s = m.sightings.get(0);
        Ray ray = m.rays.get(0);
        Visitor v = m.visitor;
        double faceRange = s.faceDepthM() * (v == null ? 1 : v.scale(s.camera())) / ray.direction().dot(s.lens().forward());
        if (v == null || now - v.lastSeen > FacePicker.OWNER_GONE_SECONDS) {
            m.point = ray.at(faceRange);
            return;
        }
        double dt = now - v.lastSeen;
        double sd = faceRange * FACE_WIDTH_NOISE_PX / Math.max(1, s.face().width());
        if (v.rangeCamera != s.camera() || !(dt > 0)) {
            // carried on from where the visitor was (triangulated, or seen by another camera) and how they were moving
            boolean triangulated = v.rangeCamera < 0 || Double.isNaN(v.pRR);
            v.range = v.predicted(now).minus(ray.origin()).dot(ray.direction());
            v.rangeRate = v.filter.velocity().dot(ray.direction());
            v.rangeCamera = s.camera();
            if (triangulated) {
                v.pRR = TRIANGULATED_RANGE_SD_M * TRIANGULATED_RANGE_SD_M;
                v.pRV = 0;
                v.pVV = CARRIED_RATE_SD_MPS * CARRIED_RATE_SD_MPS;
            }   // else the other camera's uncertainty goes on: the eye is no better known for a change of camera
            if (!(dt > 0)) {
                m.point = ray.at(v.range);
                return;
            }
        }
        // predict: constant speed, with a walker's acceleration as process noise
        double q = WALK_ACCELERATION * WALK_ACCELERATION;
        double predicted = v.range + v.rangeRate * dt;
        double pRR = v.pRR + 2 * dt * v.pRV + dt * dt * v.pVV + q * dt * dt * dt / 3;
        double pRV = v.pRV + dt * v.pVV + q * dt * dt / 2;
        double pVV = v.pVV + q * dt;
        // update with the face-size range, its noise from the face's width in pixels
        double innovationVar = pRR + sd * sd, limit = SINGLE_OUTLIER_SD * Math.sqrt(innovationVar);
        double miss = Math.max(-limit, Math.min(limit, faceRange - predicted));
        double kR = pRR / innovationVar, kV = pRV / innovationVar;
        v.range = predicted + kR * miss;
        v.rangeRate += kV * miss;
        v.pRR = (1 - kR) * pRR;
        v.pRV = (1 - kR) * pRV;
        v.pVV = pVV - kV * pRV;
        m.point = ray.at(v.range);
    }

    /**
     * A face the frame's edge cuts (walking into or out of a camera's field) has a shifted box and eye keypoints: with
     * another camera seeing the same visitor whole, its ray is left out of the triangulation.
     */
    private static void dropCutFaces(Measurement m) {
        if (m.sightings.size() < 2) return;
        List<Integer> whole = new ArrayList<>();
        for (int i = 0; i < m.sightings.size(); i++) if (!cut(m.sightings.get(i))) whole.add(i);
        if (whole.isEmpty() || whole.size() == m.sightings.size()) return;
        List<Sighting> s = new ArrayList<>();
        List<Ray> r = new ArrayList<>();
        for (int i : whole) {
            s.add(m.sightings.get(i));
            r.add(m.rays.get(i));
        }
        m.sightings.clear();
        m.rays.clear();
        for (int i = 0; i < s.size(); i++) m.add(s.get(i), r.get(i));
    }

    static boolean cut(Sighting s) {
        Box b = s.face();
        double margin = EDGE_MARGIN * b.width();
        return b.x() < margin || b.y() < margin || b.x() + b.width() > s.lens().width() - margin || b.y() + b.height() > s.lens().height() - margin;
    }

    private void update(Visitor v, Measurement m, double now) {
        TreeSet<Integer> cams = new TreeSet<>();
        for (Sighting s : m.sightings) cams.add(s.camera());
        if (m.sightings.size() >= 2) {
            double a = 1 - Math.exp(-Math.max(0, now - v.lastSeen) / SCALE_SECONDS);
            for (Sighting s : m.sightings) {
                double ratio = s.lens().depth(m.point) / s.faceDepthM();
                Double old = v.scales.get(s.camera());
                v.scales.put(s.camera(), old == null ? ratio : old + a * (ratio - old));
            }
        }
        boolean fresh = v.filter.value() == null;
        if (!fresh && !cams.equals(v.cameras) && now - v.lastSeen <= FacePicker.CHALLENGER_GAP_SECONDS) {
            // walking from one camera's field into another's: carry the step over and let it fade
            Vec expected = v.blended.plus(v.filter.velocity().times(now - v.lastSeen));
            v.offset = expected.minus(m.point);
        } else if (v.offset.length() > 0) {
            // the carried step fades at a walking pace: never a jump, and gone within a few frames
            double left = v.offset.length() - BLEND_MPS * Math.max(0, now - v.lastSeen);
            v.offset = left <= 0 ? Vec.ZERO : v.offset.times(left / v.offset.length());
        }
        v.raw = m.point;
        v.blended = m.point.plus(v.offset);
        if (!fresh && now - v.lastSeen > FacePicker.OWNER_GONE_SECONDS) v.filter.reset(v.blended, now);
        else v.filter.filter(v.blended, now);
        v.cameras = cams;
        v.lastSeen = now;
        for (Sighting s : m.sightings) {
            BoxDrift d = v.drift.computeIfAbsent(s.camera(), c -> new BoxDrift());
            d.add(s.face(), latest.get(s.camera()).seconds());   // at its own frame's time; a view fused again is not counted twice
            v.moved |= d.drifted();
        }
    }

    /** The owner this moment, or null while the owner is unseen (and not yet replaced) or nobody is there. */
    private Visitor pick(List<Visitor> seen, double now) {
        List<Visitor> eligible = seen.stream().filter(v -> !v.scenery()).toList();
        if (owner != null && !visitors.contains(owner)) owner = null;
        if (owner != null && owner.scenery()) owner = null;
        if (owner != null && now - owner.lastSeen < FacePicker.OWNER_GONE_SECONDS) {
            boolean ownerSeen = seen.contains(owner);
            double ownerDistance = owner.raw.length();
            Visitor rival = eligible.stream().filter(v -> v != owner && v.raw.length() * FacePicker.CLEARLY_LARGER <= ownerDistance)
                    .min(Comparator.comparingDouble(v -> v.raw.length())).orElse(null);
            if (rival == null) {
                if (challenger != null && now - challengerSeen > FacePicker.CHALLENGER_GAP_SECONDS) challenger = null;
            } else if (rival == challenger && now - challengerSeen <= FacePicker.CHALLENGER_GAP_SECONDS) {
                challengerSeen = now;
                if (now - challengerSince >= FacePicker.TAKE_OVER_SECONDS - 1e-9 && rival.moved) return own(rival);
            } else {
                challenger = rival;
                challengerSince = challengerSeen = now;
            }
            return ownerSeen ? owner : null;
        }
        Visitor nearest = eligible.stream().min(Comparator.comparingDouble(v -> v.raw.length())).orElse(null);
        return nearest == null ? null : own(nearest);
    }

    private Visitor own(Visitor v) {
        owner = v;
        challenger = null;
        return v;
    }

    private FusedEvent event(Visitor v, Measurement m, int count, double now, long nowNanos, int frameIndex, double millis) {
        if (v != null && m != null) {
            lastEye = heldEye = v.filter.value();
            lostAt = Double.NaN;
            Sighting first = m.sightings.get(0);
            double faceSize = first.atFaceDepth(1).length();
            return new FusedEvent(frameIndex, nowNanos, true, TrackState.TRACKING, lastEye, m.point,
                    new ArrayList<>(v.cameras), m.sightings.size() >= 2, m.residual, faceSize, count, v.id, millis);
        }
        if (Double.isNaN(lostAt)) {
            lostAt = now;
            heldEye = lastEye;
        }
        double gone = now - lostAt;
        TrackState state;
        if (heldEye == REST) state = TrackState.CENTRED;
        else if (gone <= settings.holdSeconds()) state = TrackState.HOLDING;
        else if (gone < settings.holdSeconds() + settings.easeSeconds()) state = TrackState.EASING;
        else state = TrackState.CENTRED;
        Vec eye = switch (state) {
            case HOLDING -> heldEye;
            case EASING -> {
                double t = (gone - settings.holdSeconds()) / settings.easeSeconds();
                double s = t * t * (3 - 2 * t);
                yield heldEye.plus(REST.minus(heldEye).times(s));
            }
            default -> REST;
        };
        lastEye = eye;
        return new FusedEvent(frameIndex, nowNanos, false, state, eye, null, List.of(), false, Double.NaN, Double.NaN, count,
                owner == null ? -1 : owner.id, millis);
    }
}
