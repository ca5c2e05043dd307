package org.treps.track.roomlight;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.treps.model.CameraSettings;
import org.treps.model.RoomLight;
import org.treps.track.Frame;

/**
 * The room's light, frame after frame: measures each frame ({@link RoomLightEstimator}), smooths
 * ({@link RoomLightSmoother}) and publishes the estimate. Fed on the tracker's thread ({@link #accept}, a
 * {@code HeadTracker} frame listener); {@link #latest()} is a volatile read for any thread, and the listeners hear
 * each estimate on the feeding thread.
 */
public final class RoomLightMeter implements Consumer<Frame> {
    private final Supplier<CameraSettings> settings;
    private final RoomLightSmoother smoother = new RoomLightSmoother();
    private final List<Consumer<RoomLight>> listeners = new CopyOnWriteArrayList<>();
    private volatile RoomLight latest;

    /** @param settings the camera's field of view and position, read at each frame (the dialog may change them) */
    public RoomLightMeter(Supplier<CameraSettings> settings) { this.settings = settings; }

    /** Measures {@code frame} (not kept, not modified) and publishes the smoothed estimate. */
    @Override public void accept(Frame frame) {
        RoomLight now = smoother.update(RoomLightEstimator.measure(frame.image(), settings.get()), frame.seconds());
        latest = now;
        for (Consumer<RoomLight> l : listeners) l.accept(now);
    }

    /** The newest estimate, or null before the first frame. */
    public RoomLight latest() { return latest; }

    public void addListener(Consumer<RoomLight> l) { listeners.add(l); }
}
