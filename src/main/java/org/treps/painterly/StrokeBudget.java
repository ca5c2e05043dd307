package org.treps.painterly;

import java.util.function.DoubleConsumer;

/**
 * Finds the coarseness (see {@link HertzmannPainter#paint}) whose painting has close to a requested
 * number of strokes. log(count) falls about linearly in log(coarseness) (slope about -2 while brushes
 * scale: strokes per layer ~ canvas area / grid cell area; steeper while the threshold rises), so each
 * painting run is followed by a secant step in log-log space, by false position once the target is
 * bracketed. The count is not exactly monotone (a slightly larger brush can shift the grid into
 * more cells), so a run a little above the target is painted again with the stroke cap instead of
 * chasing a window the noise may jump over. The result never has more strokes than the target.
 * StrictMath throughout: the coarseness decides every stroke, so it must not differ in the last bit
 * between JVMs or processors, or the same seed would paint differently.
 */
final class StrokeBudget {
    /** A run with at least this share of the target is accepted as it is. */
    static final double CLOSE_ENOUGH = 0.97;
    /** A run with at most this much over the target is cut to the target rather than searched further. */
    static final double CUT_DOWN = 1.08;
    static final int MAX_RUNS = 10;
    private static final double MIN_COARSENESS = 0.005, MAX_COARSENESS = 400;
    /** Slope of log(count) over log(coarseness) assumed before two runs give a measured one. */
    private static final double DEFAULT_SLOPE = -2;

    private StrokeBudget() {}

    /** Paints with a coarseness fitted to {@code target} strokes; {@code runsDone} hears the share of runs used (0..1). */
    static HertzmannPainter.Result fit(HertzmannPainter painter, int target, long seed, DoubleConsumer runsDone) {
        double logTarget = StrictMath.log(target);
        double c = 1, lastC = Double.NaN, lastCount = Double.NaN;
        double over = Double.NaN, under = Double.NaN; // largest coarseness with too many strokes, smallest with few enough
        int overCount = 0, underCount = 0;
        HertzmannPainter.Result best = null;
        for (int run = 0; run < MAX_RUNS; run++) {
            HertzmannPainter.Result r = painter.paint(c, seed, Integer.MAX_VALUE, (d, t) -> {});
            runsDone.accept((run + 1.0) / MAX_RUNS);
            int count = r.strokes().size();
            if (count <= target && count >= CLOSE_ENOUGH * target) return r;
            if (count > target && count <= CUT_DOWN * target) return painter.paint(c, seed, target, (d, t) -> {});
            if (count > target) {
                if (Double.isNaN(over) || c > over) {
                    over = c;
                    overCount = count;
                }
            } else {
                if (best == null || count > best.strokes().size()) best = r;
                if (Double.isNaN(under) || c < under) {
                    under = c;
                    underCount = count;
                }
            }
            double logC = StrictMath.log(c), logCount = StrictMath.log(Math.max(1, count));
            double next;
            if (!Double.isNaN(over) && !Double.isNaN(under) && over < under) {
                double lo = StrictMath.log(over), hi = StrictMath.log(under);
                double f = (StrictMath.log(overCount) - logTarget) / (StrictMath.log(overCount) - StrictMath.log(Math.max(1, underCount)));
                f = Math.max(0.15, Math.min(0.85, Double.isFinite(f) ? f : 0.5));
                next = StrictMath.exp(lo + (hi - lo) * f);
            } else {
                double slope = DEFAULT_SLOPE;
                if (!Double.isNaN(lastC) && StrictMath.log(c) != StrictMath.log(lastC)) {
                    double measured = (logCount - StrictMath.log(Math.max(1, lastCount))) / (logC - StrictMath.log(lastC));
                    if (measured < -0.2) slope = measured;
                }
                double step = (logTarget - logCount) / slope;
                next = StrictMath.exp(logC + Math.max(-StrictMath.log(4), Math.min(StrictMath.log(4), step)));
            }
            lastC = c;
            lastCount = count;
            next = Math.max(MIN_COARSENESS, Math.min(MAX_COARSENESS, next));
            if (next == c) break;
            c = next;
        }
        // nothing landed near the target: take the nearest run above it and cut its last layer short
        if (!Double.isNaN(over)) return painter.paint(over, seed, target, (d, t) -> {});
        return best;
    }
}
