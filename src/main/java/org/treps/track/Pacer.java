package org.treps.track;

/** Releases replay frames at their timestamps in real time, counted from the first frame asked for. */
final class Pacer {
    private long startNanos = -1;

    /** Sleeps until {@code stampNanos} after the first call; returns at once for a frame that is already late. */
    void waitUntil(long stampNanos) {
        long now = System.nanoTime();
        if (startNanos < 0) startNanos = now - stampNanos;
        long wait = startNanos + stampNanos - now;
        if (wait <= 0) return;
        try {
            Thread.sleep(wait / 1_000_000, (int) (wait % 1_000_000));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
