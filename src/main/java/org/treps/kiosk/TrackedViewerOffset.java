package org.treps.kiosk;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.DoubleSupplier;
import java.util.function.Function;
import org.treps.ui.TrackedView;
import org.treps.render.viewer.ViewerOffset;
import org.treps.track.EyeTracker;
import org.treps.track.HeadEvent;
import org.treps.track.TrackingEvent;

/**
 * Hands a tracker's latest event (one camera's or several cameras' fused) to a viewer as a {@link ViewerOffset}. It lives in cli because render
 * and track must not know each other. {@link #current()} only reads a volatile field, so the viewer's per-frame
 * poll never waits on the tracker thread; it tells the viewer of each new offset (the viewer draws on change). Closing
 * it stops the tracker.
 */
public final class TrackedViewerOffset implements ViewerOffset.Notifying, AutoCloseable {
    private final EyeTracker<? extends HeadEvent> tracker;
    private volatile HeadEvent handedOut = TrackingEvent.idle();
    private volatile Function<HeadEvent, ViewerOffset> mapping = TrackedViewerOffset::offsetOf;
    /** Tells the viewer of each new offset, so it draws on tracker events rather than free-running. */
    private final ViewerOffset.Notifying follower;

    public TrackedViewerOffset(EyeTracker<? extends HeadEvent> tracker) {
        this.tracker = tracker;
        this.follower = TrackedView.follow(tracker, e -> mapping.apply(e));
    }

    /**
     * The viewer's y runs downwards (like image rows), the tracker's upwards; x is the same way round in both. A fused
     * eye has no one camera's offsets: several cameras drive a window ({@link #asWindow}), and the centre stands until then.
     */
    static ViewerOffset offsetOf(HeadEvent e) {
        return e instanceof TrackingEvent t ? new ViewerOffset(t.viewerX(), -t.viewerY()) : ViewerOffset.CENTRE;
    }

    /**
     * A true window (the kiosk's default): the eye's full position from the tracker's pixels, distance and the
     * settings' screen geometry ({@link WindowEye}), in the window {@code aspect} (height / width) gives now.
     * Used with an off-axis {@code HeadCoupling}.
     */
    public TrackedViewerOffset asWindow(DoubleSupplier aspect) {
        mapping = e -> TrackedView.window(e, tracker.settings(), aspect.getAsDouble());
        return this;
    }

    /**
     * The seed's tilt with the settings' painting rotation (under {@link TrackedView#tiltCoupling}).
     */
    public TrackedViewerOffset asTilt() {
        mapping = e -> e instanceof TrackingEvent t ? TrackedView.tilt(t, tracker.settings()) : ViewerOffset.CENTRE;
        return this;
    }

    @Override public ViewerOffset current() {
        HeadEvent e = tracker.latest();
        handedOut = e;
        return mapping.apply(e);
    }

    @Override public void whenChanged(Runnable changed) { follower.whenChanged(changed); }

    /** The event behind the offset {@link #current()} last returned (tests compare the viewer's pose with it). */
    HeadEvent lastHandedOut() { return handedOut; }

    public EyeTracker<? extends HeadEvent> tracker() { return tracker; }

    /**
     * Starts the tracker and waits until it has delivered its first frame or failed (a missing camera fails at
     * once), at most {@code seconds}. Returns the one-line failure, or null while it runs; {@code laterFailure}
     * hears of a failure after that (a camera unplugged mid-session), on the tracker thread.
     */
    public String start(double seconds, Consumer<String> laterFailure) throws InterruptedException {
        CountDownLatch settled = new CountDownLatch(1);
        Object lock = new Object();
        boolean[] answered = {false};
        String[] early = {null};
        tracker.addListener(e -> settled.countDown());
        tracker.addStopListener(reason -> {
            boolean late;
            synchronized (lock) {
                late = answered[0];
                if (!late) early[0] = reason;
            }
            settled.countDown();
            if (late && reason != null) laterFailure.accept(reason);
        });
        tracker.start();
        settled.await((long) (seconds * 1000), TimeUnit.MILLISECONDS);
        synchronized (lock) {
            answered[0] = true;
            return early[0];
        }
    }

    /** How long `view` and `kiosk` wait for the camera's first frame before the window opens anyway. */
    public static final double CAMERA_WAIT_SECONDS = 3;

    /**
     * The tracker's one-line failure ending in what happens instead: "No camera found at index 0; head tracking is
     * off, the mouse moves the light".
     */
    public static String trackingOff(String failure, String instead) {
        int cut = failure.indexOf("; head tracking is off");
        return (cut >= 0 ? failure.substring(0, cut) : failure) + "; head tracking is off, " + instead;
    }

    @Override public void close() { tracker.close(); }
}
