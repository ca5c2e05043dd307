package org.treps.kiosk;

import sun.misc.Signal;
import sun.misc.SignalHandler;

/**
 * SIGTERM (systemd stop, a gallery's shutdown script) as a clean kiosk exit with code 0. The JVM's own handling
 * would run the shutdown hooks and exit with 143, which systemd counts as a failure. Here the handler runs
 * {@code stop} (the kiosk's ordered shutdown: drivers, then the window and its GL context, then the log) and exits
 * 0. Both steps are bounded: if {@code stop} has not returned after {@link #STOP_BOUND_MILLIS}, the exit goes on
 * without it; if the exit itself hangs (a shutdown hook that never returns) for {@link #EXIT_BOUND_MILLIS}, the JVM
 * halts with 0. A second {@code System.exit} would not do: it blocks behind the first.
 */
final class TermSignal implements AutoCloseable {
    static final long STOP_BOUND_MILLIS = 1500, EXIT_BOUND_MILLIS = 2000;
    static final int EXIT_OK = 0;
    private static final Signal TERM = new Signal("TERM");
    private final SignalHandler previous;

    private TermSignal(SignalHandler previous) {
        this.previous = previous;
    }

    /** Handles SIGTERM with {@code stop} and an exit with code 0, until {@link #close()} gives the previous handler back. */
    static TermSignal onTerm(Runnable stop) {
        return new TermSignal(Signal.handle(TERM, sig -> {
            Thread stopping = new Thread(stop, "treps-term-stop");
            stopping.setDaemon(true);
            stopping.start();
            try {
                stopping.join(STOP_BOUND_MILLIS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            ExitWatchdog.start(EXIT_OK, EXIT_BOUND_MILLIS);
            System.exit(EXIT_OK);
        }));
    }

    @Override public void close() {
        Signal.handle(TERM, previous);
    }
}
