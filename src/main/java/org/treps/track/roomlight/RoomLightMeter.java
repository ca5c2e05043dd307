package org.treps.track.roomlight;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.treps.model.CameraSettings;
import org.treps.model.RigCamera;
import org.treps.model.RoomLight;
import org.treps.track.Frame;

/**
 * The room's light, frame after frame: measures each frame ({@link RoomLightEstimator}), smooths
 * ({@link RoomLightSmoother}) and publishes the estimate. Fed on the tracker's thread ({@link #accept}, a
 * {@code HeadTracker} frame listener); {@link #latest()} is a volatile read for any thread, and the listeners hear
 * each estimate on the feeding thread.
 */
public final class RoomLightMeter implements Consumer<Frame> {
    /**
     * Frames closer than this to the last one measured are not measured (the estimate stands): the smoothing is over
     * seconds and a lamp leaves within {@link RoomLightSmoother#GONE_WITHIN}, so ten measurements a second say all
     * there is, and a 30 Hz camera costs the tracker's thread a third as much (a 320x240 frame takes a few ms).
     */
    static final double MIN_INTERVAL_SECONDS = 0.09;
    /** A longer gap between frames (a camera re-opened, the room light switched back on) starts afresh. */
    static final double GAP_SECONDS = 1.0;
    private final Supplier<CameraSettings> settings;
    private final BooleanSupplier wanted;
    /** Whether the settings' yaw and pitch turn the lamps' rays (one camera of a rig) or it looks straight out. */
    private final boolean posed;
    private final List<Consumer<RoomLight>> listeners = new CopyOnWriteArrayList<>();
    private RoomLightSmoother smoother = new RoomLightSmoother();
    private double last = Double.NaN, lastMeasured = Double.NaN;
    private volatile RoomLight latest;

    /** Measures every frame. */
    public RoomLightMeter(Supplier<CameraSettings> settings) { this(settings, () -> true); }

    /**
     * @param settings the camera's field of view and position, read at each frame (the dialog may change them)
     * @param wanted   frames are measured only while this says so (a kiosk whose room light is off spends nothing on it)
     */
    public RoomLightMeter(Supplier<CameraSettings> settings, BooleanSupplier wanted) {
        this(settings, wanted, false);
    }

    private RoomLightMeter(Supplier<CameraSettings> settings, BooleanSupplier wanted, boolean posed) {
        this.settings = settings;
        this.wanted = wanted;
        this.posed = posed;
    }

    /**
     * Measures every frame as seen by the camera the settings describe at its whole pose, yaw and pitch included
     * ({@link RoomLightEstimator#measure(org.opencv.core.Mat, double, org.treps.model.CameraPose)}): one camera of a
     * rig, as the calibration dialog shows it. Looking straight out it is {@link #RoomLightMeter(Supplier)}'s
     * estimate to the bit.
     */
    public static RoomLightMeter atPose(Supplier<CameraSettings> settings) { return new RoomLightMeter(settings, () -> true, true); }

    /** Measures {@code frame} (not kept, not modified; at most ten frames a second) and publishes the smoothed estimate. */
    @Override public void accept(Frame frame) {
        if (!wanted.getAsBoolean()) return;
        double t = frame.seconds();
        // after a gap the old lamps say nothing about the room now: take it as it is rather than fading from the past
        if (!(t - last <= GAP_SECONDS && t >= last)) {
            smoother = new RoomLightSmoother();
            lastMeasured = Double.NaN;
        }
        last = t;
        if (t - lastMeasured < MIN_INTERVAL_SECONDS && latest != null) return;
        lastMeasured = t;
        CameraSettings s = settings.get();
        RoomLight measured = posed ? RoomLightEstimator.measure(frame.image(), s.fovDegrees(), RigCamera.of(s).pose())
                : RoomLightEstimator.measure(frame.image(), s);
        RoomLight now = smoother.update(measured, t);
        latest = now;
        for (Consumer<RoomLight> l : listeners) l.accept(now);
    }

    /** The newest estimate, or null before the first frame. */
    public RoomLight latest() { return latest; }

    public void addListener(Consumer<RoomLight> l) { listeners.add(l); }
}
