package org.treps.render.viewer;

import java.util.Arrays;

/**
 * Decides the scale a moving view's frames are drawn at, from the times the last frames took: smaller when they run
 * late for the frame budget, larger again when they come well within it (a resting view's one full-size frame is the
 * screen's business, {@link ScaledScreen}, and is not timed here). Pure arithmetic, no clock and no
 * GL of its own, so that its decisions can be tested on made-up times. Not thread-safe: one render thread owns it.
 * <p>
 * A frame's cost on a CPU rasteriser goes with its pixel count, the square of the scale, so a late run is corrected in
 * one step to the scale that should just fit ({@link #AIM} of the budget); a run that would still fit the aim one
 * {@link #STEP} larger climbs that step. Between the aim and the budget nothing changes (the hysteresis), so the scale
 * settles on the largest one that keeps time: the best picture the budget allows. Each decision waits for
 * {@link #WINDOW} frames at the scale of the moment, and reads their median, so one stall (a GC, another process)
 * moves nothing.
 */
public final class RenderScale {
    public static final double MIN = 0.4, MAX = 1.0, STEP = 0.05;
    static final int WINDOW = 6;
    static final double AIM = 0.85;

    private final double budgetNanos, min;
    private final long[] times = new long[WINDOW];
    private int count;
    private double scale = MAX;

    /** A scale for {@code fps} frames a second, never below {@link #MIN}. */
    public RenderScale(double fps) {
        this(fps, MIN);
    }

    /** A scale for {@code fps} frames a second, never below {@code min} (0 < min <= 1). */
    public RenderScale(double fps, double min) {
        if (!(fps > 0 && Double.isFinite(fps))) throw new IllegalArgumentException("the frame rate must be positive, was " + fps);
        if (!(min > 0 && min <= MAX)) throw new IllegalArgumentException("the smallest scale must be in (0, 1], was " + min);
        this.budgetNanos = 1e9 / fps;
        this.min = min;
    }

    private static double sq(double v) { return v * v; }

    /** The scale to draw the next frame at, {@code min}..1. */
    public double scale() { return scale; }

    /** A frame drawn at {@link #scale()} took {@code nanos} from the start of its drawing until it was shown; returns the next scale. */
    public double frameTook(long nanos) {
        times[count++] = nanos;
        if (count < WINDOW) return scale;
        count = 0;
        long[] sorted = times.clone();
        Arrays.sort(sorted);
        double median = (sorted[WINDOW / 2 - 1] + sorted[WINDOW / 2]) / 2.0;
        if (median > budgetNanos) {
            double fits = scale * Math.sqrt(AIM * budgetNanos / median);
            // at least one step down: a run just over the budget must not sit there for good
            scale = Math.max(min, Math.min(scale - STEP, Math.floor(fits / STEP + 1e-9) * STEP));
        } else if (scale < MAX && median * sq((scale + STEP) / scale) < AIM * budgetNanos) {
            scale = Math.min(MAX, scale + STEP);   // one step up should still fit the aim: no step that would run late
        }
        scale = Math.max(min, Math.round(scale / STEP) * STEP);   // on the grid: 0.4 + 0.05 x 3 is 0.55, not 0.5499999
        return scale;
    }
}
