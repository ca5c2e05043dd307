package org.treps.kiosk;

import org.treps.io.InputFiles;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ScaledScreen;
import org.treps.render.viewer.ViewerWindow;

/**
 * One kiosk on screen, from the tracker's start to the window's close: the session (tracker, light sweep, monitor),
 * the full-screen window and, locked, the event-queue lock. Every part is handed to the {@link KioskShutdown}, which
 * stops them in order whatever ends the run.
 *
 * @param locked     only the exit chord (or SIGTERM) ends it
 * @param exitAfter  seconds until it closes by itself, or null (tests, demos)
 */
public record KioskRun(boolean locked, KioskLock.Chord chord, double sweepSeconds, double retrySeconds, long statusEveryMillis,
                       Double exitAfter) {
    /**
     * Shows {@code viewer} full screen driven by {@code head} until the run ends; returns why it ended ("window
     * closed", "exit chord ctrl+alt+Q"). The viewer, the tracker and the window are all stopped when it returns.
     * {@code inputs} are the files F5 must not replace (the painting, its maps, settings, the log and the status).
     */
    public String run(CanvasViewer viewer, HeadCoupling coupling, TrackedViewerOffset head, String source, KioskLog log, KioskStatus status,
                      InputFiles inputs, KioskShutdown shutdown) throws InterruptedException {
        return run(viewer, null, null, coupling, head, source, log, status, inputs, shutdown);
    }

    /**
     * As above, the frames shown by {@code scaled} when it is not null (an off-screen viewer's frames drawn smaller when
     * late, ScaledScreen); {@code qualityAfter} (or null) seconds in, the scale and its SSIM are logged (ScaleReport).
     */
    public String run(CanvasViewer viewer, ScaledScreen scaled, Double qualityAfter, HeadCoupling coupling, TrackedViewerOffset head,
                      String source, KioskLog log, KioskStatus status, InputFiles inputs, KioskShutdown shutdown) throws InterruptedException {
        String[] why = {"window closed"};
        KioskSession session = new KioskSession(viewer, coupling, head, source, retrySeconds, sweepSeconds, log, status, statusEveryMillis);
        shutdown.add(KioskShutdown.Stage.DRIVERS, head);
        shutdown.add(KioskShutdown.Stage.DRIVERS, session);
        // the viewer alone until the window has it: SIGTERM during the camera wait must still close the universe first
        shutdown.add(KioskShutdown.Stage.SCREEN, viewer);
        // the render thread stops with the drivers, before the window and the universe: no frame under the teardown
        if (scaled != null) shutdown.add(KioskShutdown.Stage.DRIVERS, scaled);
        String notice = session.start(TrackedViewerOffset.CAMERA_WAIT_SECONDS);
        // Esc or a close request (unlocked) closes the window and viewer on the event thread; the rest stops below
        // F5 saves a view state and snapshot even here (staff with a keyboard): never over an input, the log or the status
        ViewerWindow w = ViewerWindow.kiosk(viewer, scaled, "TRePS kiosk", notice == null ? null : notice + (locked ? "" : " Esc exits."), controls -> {
            controls.setInputs(inputs);
            controls.setMessages(log::info);
        });
        shutdown.add(KioskShutdown.Stage.SCREEN, onEventThread(w::close));
        KioskLock lock = !locked ? null : KioskLock.install(chord, () -> {
            why[0] = "exit chord " + chord.text();
            stopOnEventThread(shutdown, why[0]);
        }, what -> log.infoAtMostEvery("ignored " + what, 60, "locked: ignored " + what));
        if (lock != null) shutdown.add(KioskShutdown.Stage.LOG, lock::unlock);
        closeAfter(shutdown, exitAfter);
        log.info("window open: " + w.frame().getWidth() + "x" + w.frame().getHeight() + (locked ? ", locked" : ", Esc exits")
                + (scaled == null ? "" : scaled.automatic() ? ", render scale auto" : ", render scale " + scaled.scale()));
        if (scaled != null && qualityAfter != null) ScaleReport.after(scaled, qualityAfter, log);
        w.awaitClose();
        // the window closed: make sure every part has stopped before the caller logs the end and the JVM exits
        shutdown.stop(why[0]);
        return shutdown.reason() != null ? shutdown.reason() : why[0];
    }

    /**
     * The shutdown run from the event thread (a key, the chord): it closes the window on this very thread, so it must
     * not wait for the event thread; the drivers stop on a thread of their own first, then the window.
     */
    private static void stopOnEventThread(KioskShutdown shutdown, String why) {
        Thread t = new Thread(() -> stopQuietly(shutdown, why), "treps-kiosk-stop");
        t.setDaemon(false);
        t.start();
    }

    private static void stopQuietly(KioskShutdown shutdown, String why) {
        try {
            shutdown.stop(why);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** {@code action} run on the event thread, waited for, as a part: Java 3D's canvas and AWT's window belong to it. */
    private static AutoCloseable onEventThread(Runnable action) {
        return () -> {
            if (java.awt.EventQueue.isDispatchThread()) action.run();
            else java.awt.EventQueue.invokeAndWait(action);   // an exception in it reaches the shutdown, which goes on
        };
    }

    private static void closeAfter(KioskShutdown shutdown, Double seconds) {
        if (seconds == null) return;
        // the common pool's threads are daemons: a kiosk that ends before then is not held up by the wait
        java.util.concurrent.CompletableFuture.delayedExecutor((long) (seconds * 1000), java.util.concurrent.TimeUnit.MILLISECONDS)
                .execute(() -> stopQuietly(shutdown, "window closed"));
    }
}
