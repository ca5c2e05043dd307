package org.treps.compose;

import java.util.Objects;
import java.util.function.Consumer;
import org.treps.filters.FilterChain;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * A {@link LiveView} that turns the partial canvas into a normal map (the chain's texture filters, as a
 * build would) on a thread of its own and hands it, with whatever the receiver does with it (lighting it,
 * uploading a texture), to {@code sink} on that thread.
 *
 * <p>Which canvases become frames: the compositor offers one every few hundred strokes. Two of them are always
 * lit, whatever the machine's speed: the first offered (a refresh with no refresh before it to wait for) and the
 * first at or past half the strokes; if a frame is in the works they wait for it rather than being dropped, and
 * {@link #close()} lights them before it returns. Every other canvas is taken only when no frame is in the works
 * or waiting, at least {@code minGapNanos} after the last one was taken, and after a pause long enough that frames
 * use at most {@code maxShare} of the wall time; it is dropped otherwise (a live view wants the latest, not every
 * one). So a build's frames are "every few hundred strokes or every ~100 ms, whichever is later", and even a build
 * that lands all its strokes within 100 ms shows the surface a few hundred strokes in and half painted before the
 * receiver shows it finished: three steps of growth, counted by strokes, not by the clock.
 */
public final class LiveNormals implements LiveView, AutoCloseable {
    /** The refresh the GUI and treps view --live use: every ~100 ms at most, frames at most half the time. */
    public static final long MIN_GAP_NANOS = 100_000_000L;
    public static final double MAX_SHARE = 0.5;

    /** One live frame: the normal map of the canvas after {@code strokesDone} strokes. */
    public record Frame(HeightMap height, NormalMap normals, long strokesDone, long strokesTotal) {}

    private final FilterChain chain;
    private final Consumer<Frame> sink;
    private final long minGapNanos;
    private final double maxShare;
    private final Thread worker;
    private final Object lock = new Object();
    /** Canvases taken and not yet lit: at most the two milestones, or one other. */
    private final java.util.ArrayDeque<Frame> pending = new java.util.ArrayDeque<>();
    private boolean busy, closed, firstTaken, halfTaken;
    private long lastStart = Long.MIN_VALUE / 2, nextAllowed = Long.MIN_VALUE / 2;
    private int frames;
    private long frameNanos;
    private volatile RuntimeException failure;

    public LiveNormals(FilterChain chain, Consumer<Frame> sink) {
        this(chain, sink, MIN_GAP_NANOS, MAX_SHARE);
    }

    public LiveNormals(FilterChain chain, Consumer<Frame> sink, long minGapNanos, double maxShare) {
        if (!(maxShare > 0 && maxShare <= 1)) throw new IllegalArgumentException("maxShare must lie in (0, 1], was " + maxShare);
        this.chain = chain.enabledOnly();
        this.sink = Objects.requireNonNull(sink, "sink");
        this.minGapNanos = minGapNanos;
        this.maxShare = maxShare;
        worker = new Thread(this::run, "treps-live-normals");
        worker.setDaemon(true);
        worker.setPriority(Thread.MIN_PRIORITY);
        worker.start();
    }

    /** Called by the compositor on the building thread; never waits. */
    @Override public void update(HeightMap partial, long done, long total) {
        long now = System.nanoTime();
        synchronized (lock) {
            if (!takes(done, total, now)) return;
            boolean half = 2 * done >= total;
            firstTaken = true;
            if (half) halfTaken = true;
            lastStart = now;
            pending.add(new Frame(partial, null, done, total));
            lock.notifyAll();
        }
    }

    /** So that the compositor copies only the canvases a frame will be made of. */
    @Override public boolean wants(long done, long total) {
        synchronized (lock) {
            return takes(done, total, System.nanoTime());
        }
    }

    /** Under the lock: whether the canvas after {@code done} strokes becomes a frame (see the class comment). */
    private boolean takes(long done, long total, long now) {
        if (closed) return false;
        boolean milestone = !firstTaken || 2 * done >= total && !halfTaken;
        return milestone || !busy && pending.isEmpty() && now - lastStart >= minGapNanos && now >= nextAllowed;
    }

    /** How many frames reached the sink. */
    public int frames() {
        synchronized (lock) {
            return frames;
        }
    }

    /** The mean wall time of a frame so far (normals and the sink), in milliseconds; 0 before the first. */
    public double meanFrameMillis() {
        synchronized (lock) {
            return frames == 0 ? 0 : frameNanos / 1e6 / frames;
        }
    }

    /** The last exception a frame threw, or null: previews fail quietly, the receiver may report it. */
    public RuntimeException failure() { return failure; }

    /** Stops the worker after the frames taken (the one in the works and a milestone waiting), if any; waits for them. */
    @Override public void close() {
        synchronized (lock) {
            closed = true;
            lock.notifyAll();
        }
        try {
            worker.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void run() {
        while (true) {
            Frame f;
            synchronized (lock) {
                while (pending.isEmpty() && !closed) {
                    try {
                        lock.wait();
                    } catch (InterruptedException e) {
                        return;
                    }
                }
                if (pending.isEmpty()) return;
                f = pending.poll();
                busy = true;
            }
            long t0 = System.nanoTime();
            try {
                sink.accept(new Frame(f.height(), SurfaceBuilder.normalsOf(f.height(), chain), f.strokesDone(), f.strokesTotal()));
            } catch (RuntimeException e) {
                failure = e;   // a preview that fails must not stop the build or the next preview
            } finally {
                long spent = System.nanoTime() - t0;
                synchronized (lock) {
                    frames++;
                    frameNanos += spent;
                    busy = false;
                    // a frame that took t may be followed by the next only after t (1 - share) / share more; not the
                    // first, which pays one-off costs (JIT, thread pools, the receiver's set-up) several times a frame's
                    nextAllowed = frames == 1 ? System.nanoTime() : System.nanoTime() + (long) (spent * (1 - maxShare) / maxShare);
                }
            }
        }
    }
}
