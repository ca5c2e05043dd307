package org.treps.track;

import java.util.function.Consumer;
import org.treps.model.CameraSettings;

/**
 * What a kiosk or a viewer needs of a head tracker, one camera's ({@link HeadTracker}) or several cameras' fused
 * ({@link FusedTracker}): start and stop it, read its newest event without blocking, hear each event, hear when it
 * ends and why, hear status lines while it goes on, and see one camera's frames (one camera's room light reads them;
 * a rig's reads every camera's, {@link FusedTracker#addCameraFrameListener}).
 *
 * @param <E> the tracker's event
 */
public interface EyeTracker<E extends HeadEvent> extends AutoCloseable {
    /** Starts tracking on the tracker's own thread(s); does nothing while it runs. */
    void start();

    /** Stops it and waits a little for its threads; safe to call from any thread, any number of times. */
    void stop();

    @Override default void close() { stop(); }

    boolean isRunning();

    /** The newest event (an idle one before the first); never blocks. */
    E latest();

    /** Called on a tracker thread for every event. */
    void addListener(Consumer<E> l);

    /** Called on a tracker thread when a run ends: null after a normal end (a replay over), else the one-line failure. */
    void addStopListener(Consumer<String> l);

    /** What ended the last run early: a BadInputException when a source failed, another exception when the tracker did; else null. */
    Throwable failureCause();

    /**
     * Called with a one-line status while the tracker goes on ("camera 1: ...; the other cameras go on"); a single
     * camera has no others to go on with, so its failures end the run instead ({@link #addStopListener}).
     */
    void addStatusListener(Consumer<String> l);

    /**
     * Called on a tracker thread with each frame of the tracker's first camera, after it is tracked; a listener must
     * neither keep nor change its Mat.
     */
    void addFrameListener(Consumer<Frame> l);

    /** Frames tracked per second, per camera (the slowest of several); 0 before two frames. */
    double fps();

    /** The settings in force (shared by every camera of a rig, laid over each camera's own calibration). */
    CameraSettings settings();
}
