package org.treps.compose;

import java.util.Objects;
import java.util.function.BooleanSupplier;
import org.treps.compose.colour.ColourMix;
import org.treps.model.Progress;

/**
 * How to run a build: worker threads for the stroke filters (the result does not depend on it),
 * progress (strokes composed of total), a cancellation flag polled between strokes, and an optional
 * live view of the canvas every {@code liveViewEvery} strokes (0 = never), and whether to composite the
 * strokes' colours too ({@code colour}, null = no).
 */
public record BuildOptions(int threads, Progress progress, BooleanSupplier cancelled, LiveView liveView, int liveViewEvery,
                           Colour colour) {
    public static final int MAX_THREADS = 256;

    public BuildOptions {
        if (threads < 1 || threads > MAX_THREADS) throw new IllegalArgumentException("threads: " + threads + " lies outside 1.." + MAX_THREADS);
        Objects.requireNonNull(progress, "progress");
        Objects.requireNonNull(cancelled, "cancelled");
        Objects.requireNonNull(liveView, "liveView");
        if (liveViewEvery < 0) throw new IllegalArgumentException("liveViewEvery must not be negative, was " + liveViewEvery);
    }

    /** Composite the strokes' colours with {@code mix} over a canvas of {@code groundRgb} (0xRRGGBB). */
    public record Colour(ColourMix mix, int groundRgb) {
        public Colour {
            Objects.requireNonNull(mix, "mix");
            if ((groundRgb & 0xFF000000) != 0) throw new IllegalArgumentException("ground must be 0xRRGGBB, was " + Integer.toHexString(groundRgb));
        }
    }

    /** One thread per core, no progress, never cancelled, no live view. */
    public static BuildOptions defaults() {
        return new BuildOptions(Runtime.getRuntime().availableProcessors(), Progress.NONE, () -> false, LiveView.NONE, 0, null);
    }

    public BuildOptions withThreads(int n) { return new BuildOptions(n, progress, cancelled, liveView, liveViewEvery, colour); }
    public BuildOptions withProgress(Progress p) { return new BuildOptions(threads, p, cancelled, liveView, liveViewEvery, colour); }
    public BuildOptions withCancel(BooleanSupplier c) { return new BuildOptions(threads, progress, c, liveView, liveViewEvery, colour); }
    public BuildOptions withLiveView(LiveView view, int everyStrokes) { return new BuildOptions(threads, progress, cancelled, view, everyStrokes, colour); }
    /** @param c null for no colour image */
    public BuildOptions withColour(Colour c) { return new BuildOptions(threads, progress, cancelled, liveView, liveViewEvery, c); }
}
