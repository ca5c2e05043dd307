package org.treps.cli;

import sun.misc.Signal;
import sun.misc.SignalHandler;

/**
 * SIGTERM (systemd stop, a gallery's shutdown script) as a clean kiosk exit with code 0. The JVM's own handling
 * would run the shutdown hooks and exit with 143, which systemd counts as a failure; here the handler asks the
 * kiosk to close, as the exit chord does, and if that has not finished within {@link #GRACE_MILLIS} it exits 0
 * itself (shutdown hooks still run, so temp files and locks are still removed).
 */
final class TermSignal implements AutoCloseable {
    static final long GRACE_MILLIS = 1500;
    private static final Signal TERM = new Signal("TERM");
    private final SignalHandler previous;

    private TermSignal(SignalHandler previous) {
        this.previous = previous;
    }

    /** Handles SIGTERM with {@code close} until {@link #close()} gives the previous handler back. */
    static TermSignal onTerm(Runnable close) {
        return new TermSignal(Signal.handle(TERM, sig -> {
            close.run();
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
        }));
    }

    @Override public void close() {
        Signal.handle(TERM, previous);
    }
}
