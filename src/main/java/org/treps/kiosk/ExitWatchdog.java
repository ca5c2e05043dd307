package org.treps.kiosk;

/**
 * Bounds the JVM's exit. Shutdown hooks run to completion before the JVM ends, so one that hangs (a library's hook
 * waiting on a lock the dying kiosk holds) keeps a kiosk that was asked to stop alive for good, and systemd kills
 * it with SIGKILL. Armed, a hook of its own starts a daemon thread when the exit begins; if the exit has not
 * finished {@code millis} later, that thread halts the JVM with the status the exit was meant to have.
 */
final class ExitWatchdog {
    private ExitWatchdog() {}

    /** From now on, an exit that takes longer than {@code millis} halts with {@code status}. */
    static void armAtExit(int status, long millis) {
        Runtime.getRuntime().addShutdownHook(new Thread(() -> start(status, millis), "treps-exit-watchdog-arm"));
    }

    /** Halts with {@code status} after {@code millis}, unless the JVM has ended by then. */
    static void start(int status, long millis) {
        Thread watchdog = new Thread(() -> {
            try {
                Thread.sleep(millis);
            } catch (InterruptedException e) {
                return;
            }
            Runtime.getRuntime().halt(status);
        }, "treps-exit-watchdog");
        watchdog.setDaemon(true);
        watchdog.start();
    }
}
