package org.treps.track.roomlight;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.LongSupplier;
import java.util.function.ObjIntConsumer;
import org.treps.model.CameraRig;
import org.treps.model.RigCamera;
import org.treps.model.RoomLight;
import org.treps.track.Frame;

/**
 * The room's light from every camera of a rig ({@link RoomLightMeter}'s several-camera twin): each camera's frames are
 * measured at its own pose, at most ten a second per camera; the cameras' newest estimates are merged, a lamp two
 * cameras see triangulated ({@link RoomLightMerge#mergeAtPoses}), and smoothed ({@link RoomLightSmoother}) into one.
 * Fed on every camera's thread at once ({@code FusedTracker.addCameraFrameListener}); each camera's frames are on the
 * clock of its own source (a re-opened camera starts again at 0), so the merge runs on one clock of its own, the
 * JVM's (a replay's, in step, on its frames': {@code treps track}). {@link #latest()} is a volatile read for any
 * thread; listeners hear each estimate on the thread of the camera whose frame made it, one at a time.
 */
public final class RigRoomLightMeter implements ObjIntConsumer<Frame> {
    /**
     * A camera's estimate older than this is left out of the merge: the camera stopped delivering (a lost camera is
     * re-opened every 2 s), and its lamps then fade as any lamp no longer seen does. Three measurements' spacing at
     * the slowest rate a camera is measured at (a 15 fps camera, every second frame).
     */
    static final double STALE_SECONDS = 0.5;
    private final CameraRig rig;
    private final BooleanSupplier wanted;
    private final LongSupplier nanos;
    private final List<Consumer<RoomLight>> listeners = new CopyOnWriteArrayList<>();
    private final RoomLight[] seen;
    private final double[] seenAt, measuredAt;
    private RoomLightSmoother smoother = new RoomLightSmoother();
    private double last = Double.NaN, started = Double.NaN;
    /** Since a start, until every camera has been measured once (or {@link #STALE_SECONDS}): nothing is published. */
    private boolean waiting = true;
    private volatile RoomLight latest;
    private volatile RoomLightMerge.Merged measured;

    /** Measures while {@code wanted} says so, on the JVM's clock. */
    public RigRoomLightMeter(CameraRig rig, BooleanSupplier wanted) { this(rig, wanted, System::nanoTime); }

    /** On the clock {@code nanos} (the tests' frames' own). */
    public RigRoomLightMeter(CameraRig rig, BooleanSupplier wanted, LongSupplier nanos) {
        this.rig = rig;
        this.wanted = wanted;
        this.nanos = nanos;
        seen = new RoomLight[rig.size()];
        seenAt = new double[rig.size()];
        measuredAt = new double[rig.size()];
        java.util.Arrays.fill(measuredAt, Double.NaN);
    }

    /** Measures camera {@code camera}'s {@code frame} (not kept, not modified) and publishes the merged, smoothed estimate. */
    @Override public void accept(Frame frame, int camera) {
        if (!wanted.getAsBoolean()) return;
        synchronized (this) {
            double t = seconds();
            if (t - measuredAt[camera] < RoomLightMeter.MIN_INTERVAL_SECONDS && t >= measuredAt[camera]) return;
            measuredAt[camera] = t;
        }
        RigCamera c = rig.get(camera);
        RoomLight own = RoomLightEstimator.measure(frame.image(), c.fovDegrees(), c.pose());   // off the lock: cameras measure at once
        synchronized (this) {
            double t = seconds();
            // after a gap (the room light switched back on) the old lamps say nothing about the room now
            if (!(t - last <= RoomLightMeter.GAP_SECONDS && t >= last)) {
                smoother = new RoomLightSmoother();
                java.util.Arrays.fill(seen, null);
                started = t;
                waiting = true;
            }
            last = t;
            seen[camera] = own;
            seenAt[camera] = t;
            List<RoomLightMerge.View> fresh = new ArrayList<>();
            for (int i = 0; i < seen.length; i++)
                if (seen[i] != null && t - seenAt[i] <= STALE_SECONDS) fresh.add(new RoomLightMerge.View(i, rig.get(i).pose(), seen[i]));
            // the first estimate is the room as every camera sees it (a camera that is late does not hold it up for
            // long): from the first camera's lamps alone, the others' would fade in as if just switched on
            if (waiting && fresh.size() < seen.length && t - started < STALE_SECONDS) return;
            waiting = false;
            RoomLightMerge.Merged merged = RoomLightMerge.mergeAtPoses(fresh);
            RoomLight now = smoother.update(merged.light(), t);
            measured = merged;
            latest = now;
            for (Consumer<RoomLight> l : listeners) l.accept(now);
        }
    }

    /** The newest estimate, or null before the first frame. */
    public RoomLight latest() { return latest; }

    /**
     * The cameras' newest estimates merged, unsmoothed, with the cameras that saw each lamp and whether it was
     * triangulated: what {@link #latest()} was smoothed from (written just before it; another thread may read the
     * next one's beside it). Null before the first estimate.
     */
    public RoomLightMerge.Merged latestMeasured() { return measured; }

    public void addListener(Consumer<RoomLight> l) { listeners.add(l); }

    private double seconds() { return nanos.getAsLong() / 1e9; }
}
