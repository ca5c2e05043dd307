package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.treps.model.CameraSettings;
import org.treps.track.WindowEye.Vec;

/**
 * Fuses the faces several cameras see into visitors in the screen frame, and chooses the one who owns the view.
 * Deterministic for a given sequence of views; not thread-safe (the {@link FusedTracker} calls it under a lock).
 * <ol>
 * <li>Each camera's latest view is used while it is at most {@value #STALE_PERIODS} frame periods older than the
 *     newest; within half a period it is paired as if taken at the same moment, an older one is brought forward by the
 *     visitor's velocity (the One Euro filter's derivative) rather than waited for.</li>
 * <li>{@link SightingAssociation} groups the sightings into eyes: to known visitors, else pairs whose rays meet, else
 *     new visitors seen by one camera.</li>
 * <li>{@link EyePlacement} places each eye: triangulated, or along one camera's ray at a filtered face-size range.</li>
 * <li>{@link FusedVisitor} learns the face's scale, blends a change of cameras and smooths the eye.</li>
 * <li>{@link FusedOwnership} chooses the owner (a visitor has moved, as in the picker, once one camera's face box of
 *     them has drifted beyond the detector's noise, {@link BoxDrift}); without one the eye holds, then eases to
 *     {@link #REST}.</li>
 * </ol>
 */
public final class VisitorFusion {
    /** Where the eye rests without a visitor: straight in front of the screen centre, one metre out. */
    public static final Vec REST = new Vec(0, 0, 1.0);
    /** A view older than this many frame periods is stale: its camera does not count at this moment. */
    static final double STALE_PERIODS = 1.5;
    /** The frame period assumed until a camera has delivered two frames. */
    static final double DEFAULT_PERIOD_SECONDS = 1 / 30.0;

    private final CameraSettings settings;
    private final Map<Integer, CameraView> latest = new HashMap<>();
    private final Map<Integer, Double> periods = new HashMap<>();
    private final List<FusedVisitor> visitors = new ArrayList<>();
    private final FusedOwnership ownership = new FusedOwnership();
    private int nextId;
    private Vec lastEye = REST, heldEye = REST;
    private double lostAt = Double.NaN;

    /** @param settings the hold and ease times after the owner is lost */
    public VisitorFusion(CameraSettings settings) {
        this.settings = settings;
    }

    /** Takes one camera's new view and fuses every camera's latest at its time. */
    public FusedEvent update(CameraView view) {
        remember(view);
        return fuse(view.timestampNanos(), view.frameIndex());
    }

    /** Takes views of one moment from several cameras (a replay's frames of one index) and fuses them once. */
    public FusedEvent update(List<CameraView> views) {
        long newest = Long.MIN_VALUE;
        int index = -1;
        for (CameraView v : views) {
            remember(v);
            if (v.timestampNanos() > newest) {
                newest = v.timestampNanos();
                index = v.frameIndex();
            }
        }
        return fuse(newest, index);
    }

    private void remember(CameraView view) {
        CameraView before = latest.put(view.camera(), view);
        if (before != null && view.timestampNanos() > before.timestampNanos())
            periods.put(view.camera(), Math.min(1.0, (view.timestampNanos() - before.timestampNanos()) / 1e9));
    }

    /** Forgets every visitor and view (a new session on a new clock). */
    public void reset() {
        latest.clear();
        periods.clear();
        visitors.clear();
        ownership.reset();
        lastEye = heldEye = REST;
        lostAt = Double.NaN;
    }

    /** The box the owner was seen in by {@code camera} at the last fusion, or null (for the tiled detector to follow). */
    public Box ownerBox(int camera) {
        FusedVisitor owner = ownership.owner();
        if (owner == null) return null;
        CameraView v = latest.get(camera);
        if (v == null) return null;
        Box best = null;
        double d = SightingAssociation.GATE_M;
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
        List<EyeMeasurement> measurements = SightingAssociation.associate(sightings, age, visitors, now);
        for (EyeMeasurement m : measurements) EyePlacement.place(m, now);
        List<FusedVisitor> seen = new ArrayList<>();
        for (EyeMeasurement m : measurements) {
            if (m.point == null) continue;
            if (m.visitor == null) {
                m.visitor = new FusedVisitor(nextId++, m, now);
                visitors.add(m.visitor);
            }
            m.visitor.update(m, now);
            m.visitor.sawBoxes(m.sightings, camera -> latest.get(camera).seconds());
            seen.add(m.visitor);
        }
        FusedVisitor chosen = ownership.pick(seen, visitors, now);
        EyeMeasurement own = chosen == null ? null : measurements.stream().filter(m -> m.visitor == chosen).findFirst().orElse(null);
        return event(chosen, own, seen.size(), now, nowNanos, frameIndex, millis);
    }

    private FusedEvent event(FusedVisitor v, EyeMeasurement m, int count, double now, long nowNanos, int frameIndex, double millis) {
        if (v != null && m != null) {
            lastEye = heldEye = v.eye();
            lostAt = Double.NaN;
            Sighting first = m.sightings.get(0);
            double faceSize = first.atFaceDepth(1).length();
            return new FusedEvent(frameIndex, nowNanos, true, TrackState.TRACKING, lastEye, m.point,
                    new ArrayList<>(v.cameras()), m.triangulated, m.residual, faceSize, count, v.id, millis);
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
        FusedVisitor owner = ownership.owner();
        return new FusedEvent(frameIndex, nowNanos, false, state, eye, null, List.of(), false, Double.NaN, Double.NaN, count,
                owner == null ? -1 : owner.id, millis);
    }
}
