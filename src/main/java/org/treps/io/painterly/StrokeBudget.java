package org.treps.io.painterly;

import java.util.function.DoubleConsumer;

/**
 * Finds the coarseness (see {@link HertzmannPainter#paint}) whose painting has close to a requested
 * number of strokes. The count falls roughly with the square of the coarseness (strokes per layer ~
 * canvas area / grid cell area when brushes scale; about as fast when the threshold rises), so a few
 * painting runs, each corrected by sqrt(count / target) and then by interpolation in log space, get
 * within a few percent; the final run is capped so the count never exceeds the target.
 */
final class StrokeBudget {
    /** A run with at least this share of the target is accepted as it is. */
    static final double CLOSE_ENOUGH = 0.97;
    static final int MAX_RUNS = 10;
    private static final double MIN_COARSENESS = 0.005, MAX_COARSENESS = 400;

    private StrokeBudget() {}

    /** Paints with a coarseness fitted to {@code target} strokes; {@code runsDone} hears the share of runs used (0..1). */
    static HertzmannPainter.Result fit(HertzmannPainter painter, int target, long seed, DoubleConsumer runsDone) {
        double coarseness = 1;
        double over = Double.NaN, under = Double.NaN; // largest coarseness with too many strokes, smallest with few enough
        int overCount = 0, underCount = 0;
        HertzmannPainter.Result best = null;
        for (int run = 0; run < MAX_RUNS; run++) {
            HertzmannPainter.Result r = painter.paint(coarseness, seed, Integer.MAX_VALUE, (d, t) -> {});
            runsDone.accept((run + 1.0) / MAX_RUNS);
            int count = r.strokes().size();
            if (count <= target && count >= CLOSE_ENOUGH * target) return r;
            if (count > target) {
                if (Double.isNaN(over) || coarseness > over) {
                    over = coarseness;
                    overCount = count;
                }
            } else {
                if (best == null || count > best.strokes().size()) best = r;
                if (Double.isNaN(under) || coarseness < under) {
                    under = coarseness;
                    underCount = count;
                }
            }
            double next;
            if (!Double.isNaN(over) && !Double.isNaN(under)) {
                // interpolate log(count) linearly in log(coarseness), kept away from the bracket's ends
                double lo = Math.log(over), hi = Math.log(under);
                double f = (Math.log(overCount) - Math.log(target)) / (Math.log(overCount) - Math.log(Math.max(1, underCount)));
                f = Math.max(0.15, Math.min(0.85, Double.isFinite(f) ? f : 0.5));
                next = Math.exp(lo + (hi - lo) * f);
            } else {
                double factor = count == 0 ? 0.25 : Math.sqrt((double) count / target);
                next = coarseness * Math.max(0.25, Math.min(4, factor));
            }
            next = Math.max(MIN_COARSENESS, Math.min(MAX_COARSENESS, next));
            if (next == coarseness) break;
            coarseness = next;
        }
        // nothing landed in the window: take the nearest run above the target and cut its last layer short
        if (!Double.isNaN(over)) return painter.paint(over, seed, target, (d, t) -> {});
        return best;
    }
}
