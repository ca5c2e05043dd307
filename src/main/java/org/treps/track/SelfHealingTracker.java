package org.treps.track;

import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.treps.model.BadInputException;

/**
 * Keeps a tracker ({@link HeadTracker}, or several cameras' {@link FusedTracker}) going for as long as an unattended kiosk runs. When its source goes away (camera
 * unplugged or reset, a replay's files gone or at their end) or stops delivering for {@code staleSeconds}, the
 * listener hears "tracking off" at once, and the tracker is started again every {@code retrySeconds} until frames
 * come back, when the listener hears "tracking on". A detector or tracker failure is reported as an error and
 * tracking restarts after a second. Repeated failed retries are not reported again: a kiosk with its camera
 * unplugged over a weekend logs one line, not tens of thousands.
 *
 * <p>Listeners are called on the tracker thread or on this class's one watchdog thread ("treps-tracker-watch").
 */
public final class SelfHealingTracker implements AutoCloseable {
    /** What a kiosk does with the tracker's health. */
    public interface Listener {
        /** Frames arrive: the first time ({@code offSeconds} NaN) or again after being off that long. */
        void trackingOn(String source, double offSeconds);

        /** Tracking has stopped for {@code why}; the kiosk should show something else until {@link #trackingOn}. */
        void trackingOff(String why);

        /** The detector or tracker itself failed (not the source); tracking restarts by itself. */
        void error(String why, Throwable cause);
    }

    public enum Health { STARTING, TRACKING, OFF }

    public static final String THREAD_NAME = "treps-tracker-watch";
    private static final long WATCH_MILLIS = 100;
    /** A run that has delivered nothing for this many stale periods is abandoned (a read stuck in a driver) and restarted. */
    private static final int STUCK_PERIODS = 5;

    private final EyeTracker<?> tracker;
    private final String source;
    private final long retryMillis;
    private final long staleNanos;
    private final Listener listener;
    private final ScheduledExecutorService timer;
    private volatile long lastFrameNanos;
    private long offSince;
    private Health health = Health.STARTING;
    private boolean closed;
    private int restarts;

    /**
     * @param source       what the tracker reads, for messages ("camera 0", "replay frames/")
     * @param retrySeconds how long to wait between attempts to re-open a lost source
     * @param staleSeconds how long without a frame counts as lost while the source still seems open
     */
    public SelfHealingTracker(EyeTracker<?> tracker, String source, double retrySeconds, double staleSeconds, Listener listener) {
        if (!(retrySeconds > 0) || !(staleSeconds > 0)) throw new IllegalArgumentException("retry and stale times must be positive");
        this.tracker = tracker;
        this.source = source;
        this.retryMillis = Math.round(retrySeconds * 1000);
        this.staleNanos = Math.round(staleSeconds * 1e9);
        this.listener = listener;
        this.timer = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, THREAD_NAME);
            t.setDaemon(true);
            return t;
        });
        tracker.addListener(e -> frameArrived());
        tracker.addStopListener(this::runEnded);
    }

    /** Starts tracking and the watchdog. */
    public void start() {
        timer.scheduleWithFixedDelay(this::watch, WATCH_MILLIS, WATCH_MILLIS, TimeUnit.MILLISECONDS);
        tracker.start();
    }

    public EyeTracker<?> tracker() { return tracker; }

    public synchronized Health health() { return health; }

    /** How many times tracking has been restarted after a loss or an error. */
    public synchronized int restarts() { return restarts; }

    /** Waits until the first frame or the first failure, at most {@code seconds}; returns the health then. */
    public synchronized Health awaitFirstOutcome(double seconds) throws InterruptedException {
        long end = System.nanoTime() + Math.round(seconds * 1e9);
        for (long left; health == Health.STARTING && (left = end - System.nanoTime()) > 0; )
            TimeUnit.NANOSECONDS.timedWait(this, left);
        return health;
    }

    private void frameArrived() {
        lastFrameNanos = System.nanoTime();
        double off;
        synchronized (this) {
            if (health == Health.TRACKING || closed) return;
            off = health == Health.STARTING ? Double.NaN : (lastFrameNanos - offSince) / 1e9;
            health = Health.TRACKING;
            notifyAll();
        }
        listener.trackingOn(source, off);
    }

    private void runEnded(String reason) {
        Throwable cause = tracker.failureCause();
        boolean error = cause != null && !(cause instanceof BadInputException);
        synchronized (this) {
            if (closed) return;
        }
        if (error) listener.error(reason, cause);
        goOff(reason != null ? reason : source + " ended");
        schedule(error ? Math.min(1000, retryMillis) : retryMillis);
    }

    private void watch() {
        long silent = System.nanoTime() - lastFrameNanos;
        Health h = health();
        if (h == Health.TRACKING && silent > staleNanos) {
            goOff("no frame from " + source + " for " + String.format(java.util.Locale.ROOT, "%.1f s", silent / 1e9));
        } else if (h == Health.OFF && tracker.isRunning() && silent > STUCK_PERIODS * staleNanos && silent > retryMillis * 1_000_000L) {
            // the run is alive but silent: most likely a read stuck in the camera driver; abandon it and start afresh
            lastFrameNanos = System.nanoTime();
            tracker.stop();
            schedule(0);
        }
    }

    private void goOff(String why) {
        synchronized (this) {
            if (closed || health == Health.OFF) return;
            health = Health.OFF;
            offSince = System.nanoTime();
            notifyAll();
        }
        listener.trackingOff(why);
    }

    private void schedule(long delayMillis) {
        synchronized (this) {
            if (closed) return;
        }
        try {
            timer.schedule(this::restart, delayMillis, TimeUnit.MILLISECONDS);
        } catch (java.util.concurrent.RejectedExecutionException closing) {
            // closed meanwhile: nothing to restart
        }
    }

    private void restart() {
        synchronized (this) {
            // under the lock, so that close() cannot come between the check and the start and leave a run behind
            if (closed || tracker.isRunning()) return;
            restarts++;
            lastFrameNanos = System.nanoTime();
            tracker.start();
        }
    }

    /** Stops the watchdog and the tracker; safe to call twice. */
    @Override public void close() {
        synchronized (this) {
            closed = true;
            notifyAll();
        }
        timer.shutdownNow();
        tracker.close();
    }
}
