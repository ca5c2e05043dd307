package org.treps.track;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.function.IntToDoubleFunction;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/**
 * One visitor the fusion follows in 3-D: where they were last placed, what the cameras have taught about their face
 * ({@link FaceScale}, kept for as long as the visitor is followed, not passed on to the next one: another face is
 * another size), their range along one camera's ray while only it sees them ({@link RangeFilter}), and the smoothed eye
 * shown for them. When the cameras that see them change (walking from one field into another) the step between the
 * old and the new estimate is carried over and fades at {@value #BLEND_MPS} m/s instead of jumping; then a One Euro
 * filter in metres smooths the eye. Not thread-safe.
 */
final class FusedVisitor {
    /** The step at a change of cameras fades out at this speed (1.7 cm a frame at 30 Hz, under a hand-over's 2 cm). */
    static final double BLEND_MPS = 0.5;
    /** One Euro filter on the fused eye: cutoff at rest (Hz) and its rise per m/s: a still head is steady, a walk lags little. */
    static final double MIN_CUTOFF_HZ = 1.0, BETA_PER_MPS = 16.0;

    final int id;
    final FaceScale scale = new FaceScale();
    final RangeFilter range = new RangeFilter();
    private final double firstSeen;
    /** Each camera's face boxes of this visitor, for the drift test (a camera's pixels carry the detector's noise). */
    private final Map<Integer, BoxDrift> drift = new HashMap<>();
    private final OneEuroFilter3 filter = new OneEuroFilter3(MIN_CUTOFF_HZ, BETA_PER_MPS);
    /** The last measured point, and the same with the hand-over's step still being faded. */
    Vec raw;
    private Vec blended, offset = Vec.ZERO;
    double lastSeen;
    private TreeSet<Integer> cameras = new TreeSet<>();
    private boolean moved;

    /** A new visitor where {@code m} (already placed) puts them. */
    FusedVisitor(int id, EyeMeasurement m, double now) {
        this.id = id;
        raw = blended = m.point;
        firstSeen = lastSeen = now;
        if (!m.triangulated) {
            Sighting s = m.sightings.get(0);
            Ray ray = m.rays.get(0);
            range.start(s.camera(), EyePlacement.along(ray, m.point), 0, m.rangeSd, EyePlacement.NEW_RATE_SD_MPS);
        }
    }

    /** Where the visitor will be at {@code seconds}, walking on as they were. */
    Vec predicted(double seconds) { return raw.plus(filter.velocity().times(Math.max(0, seconds - lastSeen))); }

    /**
     * The visitor's velocity, m/s: the One Euro filter's, of consecutive samples low-passed at 1 Hz. (The measured
     * points' own derivative, which leaves out the hand-over's fading step, was tried on 2026-12-24: on the arc replay
     * it followed the fast range changes worse, 71 % of the arc within 5 cm against 74 %.)
     */
    Vec velocity() { return filter.velocity(); }

    /** The smoothed eye, or null before the first {@link #update}. */
    Vec eye() { return filter.value(); }

    TreeSet<Integer> cameras() { return cameras; }

    boolean moved() { return moved; }

    boolean scenery() { return !moved && lastSeen - firstSeen >= FacePicker.SCENERY_SECONDS - 1e-9; }

    /** Takes this moment's placed measurement: learns the face scale, blends a change of cameras, smooths the eye. */
    void update(EyeMeasurement m, double now) {
        TreeSet<Integer> cams = new TreeSet<>();
        for (Sighting s : m.sightings) cams.add(s.camera());
        if (m.triangulated)
            for (Sighting s : m.sightings) if (!EyePlacement.cut(s)) scale.learn(s.lens().depth(m.point) / s.faceDepthM());
        boolean fresh = filter.value() == null;
        if (!fresh && !cams.equals(cameras) && now - lastSeen <= FacePicker.CHALLENGER_GAP_SECONDS) {
            // walking from one camera's field into another's: carry the step over and let it fade
            Vec expected = blended.plus(filter.velocity().times(now - lastSeen));
            offset = expected.minus(m.point);
        } else if (offset.length() > 0) {
            // the carried step fades at a walking pace: never a jump, and gone within a few frames
            double left = offset.length() - BLEND_MPS * Math.max(0, now - lastSeen);
            offset = left <= 0 ? Vec.ZERO : offset.times(left / offset.length());
        }
        raw = m.point;
        blended = m.point.plus(offset);
        if (!fresh && now - lastSeen > FacePicker.OWNER_GONE_SECONDS) filter.reset(blended, now);
        else filter.filter(blended, now);
        cameras = cams;
        lastSeen = now;
    }

    /**
     * Notes each sighting's face box at its own frame's time ({@code frameSeconds} of its camera; a view fused again is
     * not counted twice): the visitor has moved, as in the picker, once one camera's box of them has drifted beyond the
     * detector's noise ({@link BoxDrift}: the same jitter whatever the camera).
     */
    void sawBoxes(List<Sighting> sightings, IntToDoubleFunction frameSeconds) {
        for (Sighting s : sightings) {
            BoxDrift d = drift.computeIfAbsent(s.camera(), c -> new BoxDrift());
            d.add(s.face(), frameSeconds.applyAsDouble(s.camera()));
            moved |= d.drifted();
        }
    }
}
