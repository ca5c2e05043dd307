package org.treps.kiosk;

import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.DoubleFunction;
import org.treps.model.BadInputException;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.FrameCounter;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.LightSweep;
import org.treps.track.SelfHealingTracker;

/**
 * One kiosk run's moving parts joined up: the self-healing tracker drives the viewer while frames come, the light
 * sweep takes over within a second when they stop (and hands back when they return), and a monitor thread
 * ("treps-kiosk-monitor") logs frame-rate drops and rewrites the status file. Kept apart from the window so that a
 * test can run it on an off-screen viewer.
 */
final class KioskSession implements SelfHealingTracker.Listener, AutoCloseable {
    /** Below this many frames a second the kiosk logs a drop: motion is visibly uneven. */
    static final double LOW_FPS = 20;
    static final long STATUS_EVERY_MILLIS = 10_000;
    private static final String SWEEP = "the light sweeps slowly by itself.";
    /** Frame rates of the first seconds (window opening, shader compiling) say nothing about the run. */
    private static final long FPS_GRACE_NANOS = 5_000_000_000L;

    private final CanvasViewer viewer;
    private final HeadCoupling coupling;
    private final TrackedViewerOffset head;
    private final SelfHealingTracker healer;
    private final Lighting lighting;
    private final double sweepSeconds;
    private final KioskLog log;
    private final KioskStatus status;
    private final long statusEveryMillis;
    private final ScheduledExecutorService monitor = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "treps-kiosk-monitor");
        t.setDaemon(true);
        return t;
    });
    private final long started = System.nanoTime();
    private volatile String firstNotice;
    private long lastFrames = -1, lastFramesAt, lastAsked;
    private boolean slow;
    private int fastSeconds;

    KioskSession(CanvasViewer viewer, HeadCoupling coupling, TrackedViewerOffset head, String source, double retrySeconds, double sweepSeconds,
                 KioskLog log, KioskStatus status, long statusEveryMillis) {
        this.viewer = viewer;
        this.coupling = coupling;
        this.head = head;
        this.lighting = viewer.lighting();
        this.sweepSeconds = sweepSeconds;
        this.log = log;
        this.status = status;
        this.statusEveryMillis = statusEveryMillis;
        this.healer = new SelfHealingTracker(head.tracker(), source, retrySeconds, 1.0, this);
        head.tracker().addListener(status::saw);
        // several cameras: one that fails or comes back says so while the others go on
        head.tracker().addStatusListener(log::warn);
    }

    /**
     * Starts tracking and the monitor, and waits up to {@code seconds} for the first frame or failure.
     *
     * @return the notice to show on screen when tracking is off from the start, else null
     */
    String start(double seconds) throws InterruptedException {
        sweep();
        status.write();
        healer.start();
        monitor.scheduleWithFixedDelay(this::sampleFrameRate, 1000, 1000, TimeUnit.MILLISECONDS);
        monitor.scheduleWithFixedDelay(this::writeStatus, statusEveryMillis, statusEveryMillis, TimeUnit.MILLISECONDS);
        SelfHealingTracker.Health h = healer.awaitFirstOutcome(seconds);
        status.state("running");
        return h == SelfHealingTracker.Health.OFF ? firstNotice : null;
    }

    SelfHealingTracker healer() { return healer; }

    @Override public void trackingOn(String source, double offSeconds) {
        // the light goes back where it was put: first through a sweep that stands still, so that a frame already
        // under way with the moving sweep cannot leave the light where that frame put it, then no sweep at all
        Light placed = lighting.light();
        DoubleFunction<Light> standStill = t -> placed;
        viewer.handOver(head, coupling, standStill);
        try {
            // only that sweep goes: reading "still tracking?" instead raced with a trackingOff that had just put the
            // moving sweep in, and the light then stood still for good (KioskSessionTest: "the light at ten places")
            monitor.schedule(() -> viewer.replaceLightSweep(standStill, null), 1, TimeUnit.SECONDS);
        } catch (java.util.concurrent.RejectedExecutionException closing) {
            // the kiosk is closing
        }
        status.tracking(true);
        status.restarts(healer.restarts());
        log.info("head tracking is on: frames from " + source
                + (Double.isNaN(offSeconds) ? "" : String.format(Locale.ROOT, " again after %.1f s off", offSeconds)));
        writeStatus();
    }

    @Override public void trackingOff(String why) {
        viewer.roomLight().show(null);   // no frames, no room: the sweep shows instead
        sweep();
        status.tracking(false);
        String line = TrackedViewerOffset.trackingOff(why, SWEEP);
        if (firstNotice == null) firstNotice = line;
        log.warn(line);
        writeStatus();
    }

    @Override public void error(String why, Throwable cause) {
        log.error("tracker error, tracking restarts: " + why, cause);
    }

    private void sweep() {
        viewer.handOver(null, coupling, LightSweep.ellipse(lighting.light(), sweepSeconds));
    }

    /** Once a second: the frame rate over that second; a drop below {@link #LOW_FPS} is logged, and the recovery. */
    private void sampleFrameRate() {
        long now = System.nanoTime(), frames = FrameCounter.framesDrawn(viewer), asked = viewer.offsetChanges();
        boolean freeRuns = viewer.freeRuns();
        if (lastFrames >= 0 && now > lastFramesAt) {
            double seconds = (now - lastFramesAt) / 1e9, fps = (frames - lastFrames) / seconds;
            // drawing on change, a viewer is slow only when asked for more frames than it drew: a visitor standing
            // still, or nobody there, asks for none
            double wanted = freeRuns ? Double.POSITIVE_INFINITY : (asked - lastAsked) / seconds;
            status.frameRates(fps, freeRuns ? fps : wanted, head.tracker().fps(), frames);
            if (now - started > FPS_GRACE_NANOS) {
                if (!slow && fps < LOW_FPS && wanted >= LOW_FPS) {
                    slow = true;
                    fastSeconds = 0;
                    log.infoAtMostEvery("slow", 600, String.format(Locale.ROOT, "frame rate dropped below %.0f fps: %.1f fps", LOW_FPS, fps));
                } else if (slow && fps >= LOW_FPS && ++fastSeconds >= 5) {
                    slow = false;
                    log.infoAtMostEvery("fast", 600, String.format(Locale.ROOT, "frame rate back above %.0f fps: %.1f fps", LOW_FPS, fps));
                }
            }
        }
        lastFrames = frames;
        lastAsked = asked;
        lastFramesAt = now;
    }

    private synchronized void writeStatus() {
        try {
            status.restarts(healer.restarts());
            status.write();
        } catch (BadInputException e) {
            log.infoAtMostEvery("status", 600, e.getMessage());
        }
    }

    /** Stops tracking and the monitor; the status file's last word is "stopped". */
    @Override public void close() {
        monitor.shutdownNow();
        try {
            monitor.awaitTermination(1, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        healer.close();
        status.state("stopped");
        status.tracking(false);
        writeStatus();
    }
}
