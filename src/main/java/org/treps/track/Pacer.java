package org.treps.track;

/**
 * Releases replay frames at their timestamps in real time, counted from the first frame asked for. A reader that
 * falls behind is not handed the frames it missed one after another, each later than the last (a replay once ran
 * seconds behind on a loaded machine, docs/performance.md, "Event-driven frames"): like a camera that overwrites
 * its buffer, the source skips to the newest frame that is due ({@link #isDue}).
 */
final class Pacer {
    private long startNanos = -1;

    /** Whether the frame at {@code stampNanos} is due already: a later frame than one asked for now is, so skip to it. */
    boolean isDue(long stampNanos) {
        return startNanos >= 0 && System.nanoTime() - startNanos >= stampNanos;
    }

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
