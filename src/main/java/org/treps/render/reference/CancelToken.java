package org.treps.render.reference;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntConsumer;

/**
 * Stops a row-parallel render ({@link HorizonRenderer}, {@link PreviewRenderer}) from another thread: the renderer
 * asks before each row and throws {@link RenderCancelledException} once {@link #cancel()} was called, so the work
 * stops within the rows already under way, at most one per rendering thread. It counts the rows finished after the
 * cancel, the measure of how promptly the render stopped. Thread-safe; one token per render.
 */
public final class CancelToken {
    private volatile boolean cancelled;
    private final AtomicInteger rows = new AtomicInteger(), rowsAfterCancel = new AtomicInteger();
    private final IntConsumer rowListener;

    public CancelToken() { this(y -> {}); }

    /** @param rowListener called on the rendering thread after each finished row with its index (tests hold a render there) */
    public CancelToken(IntConsumer rowListener) { this.rowListener = rowListener; }

    /** Asks the render to stop; any thread, any number of times. */
    public void cancel() { cancelled = true; }

    public boolean cancelled() { return cancelled; }

    /** Rows finished so far, before and after a cancel. */
    public int rowsDone() { return rows.get(); }

    /** Rows finished after {@link #cancel()}: those already under way when it came. */
    public int rowsAfterCancel() { return rowsAfterCancel.get(); }

    /** Before row {@code y}: refuses to start it once cancelled. */
    void beforeRow(int y) {
        if (cancelled) throw new RenderCancelledException(y, rows.get());
    }

    void rowDone(int y) {
        rows.incrementAndGet();
        if (cancelled) rowsAfterCancel.incrementAndGet();
        rowListener.accept(y);
    }
}
