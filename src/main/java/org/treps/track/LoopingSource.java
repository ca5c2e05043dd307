package org.treps.track;

import java.util.function.LongFunction;
import java.util.function.Supplier;

/**
 * A recording played again and again ({@code --replay PATH --loop}, for shows and soak tests). Each pass opens a
 * fresh source, so a pass reads the files as they are then; frame indices and timestamps carry on across passes,
 * one frame interval apart, because the smoother would take a timestamp that jumps back as a frozen clock.
 */
public final class LoopingSource implements FrameSource, FrameRate {
    private final LongFunction<FrameSource> open;
    private FrameSource current;
    private int passes;
    private long offsetNanos, lastStamp = -1;
    private int indexOffset, lastIndex = -1;
    private double fps = 30;

    /** @param open opens one pass of the recording; called on the reading thread */
    public LoopingSource(Supplier<FrameSource> open) {
        this.open = offset -> open.get();
    }

    /** @param open opens one pass of the recording whose first frame is due at the given offset of the whole run */
    LoopingSource(LongFunction<FrameSource> open) {
        this.open = open;
    }

    /** The next frame, starting the recording over at its end; null only when a fresh pass yields no frame at all. */
    @Override public Frame next() {
        if (current == null) openPass();
        Frame f = current.next();
        if (f == null) {
            // start over one frame interval after the last frame
            offsetNanos = lastStamp < 0 ? offsetNanos : lastStamp + Math.round(1e9 / fps);
            indexOffset = lastIndex + 1;
            current.close();
            current = null;
            openPass();
            f = current.next();
            if (f == null) return null;   // an empty recording would loop forever without ever yielding a frame
        }
        Frame out = new Frame(f.image(), f.index() + indexOffset, f.timestampNanos() + offsetNanos);
        lastStamp = out.timestampNanos();
        lastIndex = out.index();
        return out;
    }

    private void openPass() {
        current = open.apply(offsetNanos);
        passes++;
        if (current instanceof FrameRate r && r.fps() > 0) fps = r.fps();
    }

    /** How many passes have been opened, the one playing included. */
    public int passes() { return passes; }

    @Override public double fps() { return fps; }

    @Override public String description() {
        return (current != null ? current.description() : "replay") + " (looped)";
    }

    @Override public void close() {
        if (current != null) current.close();
        current = null;
    }
}
