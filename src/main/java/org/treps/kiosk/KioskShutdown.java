package org.treps.kiosk;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * The kiosk's one way out, whatever ends it: the exit chord, a window closed unlocked, {@code --exit-after} or
 * SIGTERM. The parts started so far stop in a fixed order: first what drives the picture (tracker, light sweep,
 * monitor), then the screen (the window and the viewer's Java 3D universe, whose cleanup destroys the GL context on
 * the renderer thread and returns once it is gone), then the log. Only then may the JVM exit: an exit while Java 3D
 * was still drawing ran the process's exit handlers under llvmpipe's rasteriser threads, the SIGSEGV in
 * swrast_dri.so and the SIGABRT from J3D-Renderer-1 of issue 21 (docs/decisions/kiosk-stops-the-renderer-first.md).
 * <p>
 * The SIGTERM handler is installed by {@link #onTerm} before anything else of the kiosk runs, so a stop during the
 * surface build or the camera wait exits 0 as well. Thread-safe.
 */
public final class KioskShutdown implements AutoCloseable {
    /** The order parts stop in. */
    public enum Stage { DRIVERS, SCREEN, LOG }

    private final Map<Stage, List<AutoCloseable>> parts = new EnumMap<>(Stage.class);
    private final TermSignal term;
    private boolean stopped;
    private final java.util.concurrent.CountDownLatch done = new java.util.concurrent.CountDownLatch(1);
    private volatile String reason;

    private KioskShutdown(boolean handleTerm) {
        for (Stage s : Stage.values()) parts.put(s, new ArrayList<>());
        this.term = handleTerm ? TermSignal.onTerm(() -> {
            try {
                stop("SIGTERM");
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }) : null;
    }

    /** A shutdown that SIGTERM runs, from now until {@link #close()}; the process then exits 0. */
    public static KioskShutdown onTerm() { return new KioskShutdown(true); }

    /** A shutdown with no signal handler (tests that run a kiosk inside their own JVM). */
    static KioskShutdown withoutSignals() { return new KioskShutdown(false); }

    /**
     * Registers {@code part} to stop at {@code stage}. After the shutdown has run, the part stops at once instead:
     * a window that opens while SIGTERM is being handled must not outlive it.
     */
    public void add(Stage stage, AutoCloseable part) {
        synchronized (this) {
            if (!stopped) {
                parts.get(stage).add(part);
                return;
            }
        }
        closeQuietly(part);
    }

    /**
     * Runs the shutdown once: every part, stage by stage, the last registered of a stage first. A later call waits
     * until the first has finished (the main thread must not exit under a chord's shutdown still closing the window),
     * so it must not come from a thread a part needs: the event thread starts a thread of its own for it. {@code why}
     * ("SIGTERM", "exit chord ctrl+alt+Q") is kept for the log's last line.
     */
    public void stop(String why) throws InterruptedException {
        List<AutoCloseable> order = new ArrayList<>();
        boolean second;
        synchronized (this) {
            second = stopped;
            stopped = true;
            if (!second) {
                reason = why;
                for (Stage s : Stage.values()) {
                    List<AutoCloseable> stage = parts.get(s);
                    for (int i = stage.size() - 1; i >= 0; i--) order.add(stage.get(i));
                }
            }
        }
        if (second) {
            done.await();
            return;
        }
        try {
            for (AutoCloseable part : order) closeQuietly(part);
        } finally {
            done.countDown();
        }
    }

    /** Why the shutdown ran, or null while it has not. */
    public String reason() { return reason; }

    public synchronized boolean stopped() { return stopped; }

    private static void closeQuietly(AutoCloseable part) {
        try {
            part.close();
        } catch (Exception | LinkageError e) {
            // one part failing to stop must not keep the others running; the log (if still open) has the kiosk's story
        }
    }

    /** Gives SIGTERM back to the JVM's own handling; the parts are not stopped here (see {@link #stop}). */
    @Override public void close() {
        if (term != null) term.close();
    }
}
