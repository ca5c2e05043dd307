package org.treps.cli;

import sun.misc.Signal;
import sun.misc.SignalHandler;

/**
 * SIGTERM (systemd stop, a gallery's shutdown script) as a clean kiosk exit with code 0. The JVM's own handling
 * would run the shutdown hooks and exit with 143, which systemd counts as a failure. Here the handler itself stops
 * the kiosk's work ({@code stop}: tracker, status file, log) and exits 0, leaving the window and Java 3D to the
 * JVM's exit; closing a Java 3D universe on a loaded machine can take longer than the 2 s a stop may take. If
 * {@code stop} hangs, the JVM exits 0 after {@link #GRACE_MILLIS} anyway (shutdown hooks still run, so temp
 * files and locks are still removed).
 */
final class TermSignal implements AutoCloseable {
    static final long GRACE_MILLIS = 1000;
    private static final Signal TERM = new Signal("TERM");
    private final SignalHandler previous;

    private TermSignal(SignalHandler previous) {
        this.previous = previous;
    }

    /** Handles SIGTERM with {@code stop} and an exit with code 0, until {@link #close()} gives the previous handler back. */
    static TermSignal onTerm(Runnable stop) {
        return new TermSignal(Signal.handle(TERM, sig -> {
            Thread fallback = new Thread(() -> {
                try {
                    Thread.sleep(GRACE_MILLIS);
                } catch (InterruptedException e) {
                    return;
                }
                System.exit(Main.OK);
            }, "treps-term-fallback");
            fallback.setDaemon(true);
            fallback.start();
            try {
                stop.run();
            } finally {
                System.exit(Main.OK);
            }
        }));
    }

    @Override public void close() {
        Signal.handle(TERM, previous);
    }
}
