package org.treps.compose;

import java.util.Objects;
import java.util.function.Consumer;
import org.treps.filters.FilterChain;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * A {@link LiveView} that turns the partial canvas into a normal map (the chain's texture filters, as a
 * build would) on a thread of its own and hands it, with whatever the receiver does with it (lighting it,
 * uploading a texture), to {@code sink} on that thread. So that watching never slows the build much, a
 * canvas is taken only when no frame is in the works, at least {@code minGapNanos} after the last one
 * began, and after a pause long enough that frames use at most {@code maxShare} of the wall time.
 * Canvases offered meanwhile are dropped: a live view wants the latest, not every one.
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
    private Frame pending;
    private boolean busy, closed;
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
            if (closed || busy || now - lastStart < minGapNanos || now < nextAllowed) return;
            busy = true;
            lastStart = now;
            pending = new Frame(partial, null, done, total);
            lock.notifyAll();
        }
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

    /** Stops the worker after the frame in the works, if any; waits for it. */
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
                while (pending == null && !closed) {
                    try {
                        lock.wait();
                    } catch (InterruptedException e) {
                        return;
                    }
                }
                if (pending == null) return;
                f = pending;
                pending = null;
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
