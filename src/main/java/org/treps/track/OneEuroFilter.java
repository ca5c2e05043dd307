package org.treps.track;

/**
 * The One Euro filter of Casiez, Roussel and Vogel (CHI 2012) for a 2D point: a low-pass filter whose cutoff
 * rises with speed, so a still head gives a still point (cutoff near minCutoff) and a moving one little lag.
 * Both axes share one cutoff, driven by the speed of the point, so a diagonal move is not filtered unevenly.
 * Not thread-safe.
 */
public final class OneEuroFilter {
    /** Cutoff of the speed estimate itself; the paper's recommended 1 Hz. */
    static final double DERIVATIVE_CUTOFF_HZ = 1.0;
    private final double minCutoffHz, beta;
    private double x, y, dx, dy;
    private double lastSeconds;
    private boolean primed;

    /**
     * @param minCutoffHz cutoff at rest, in Hz; lower is steadier
     * @param beta        cutoff increase per pixel/second of speed; higher lags less when moving
     */
    public OneEuroFilter(double minCutoffHz, double beta) {
        if (!(minCutoffHz > 0) || !(beta >= 0)) throw new IllegalArgumentException("need minCutoff > 0 and beta >= 0, was " + minCutoffHz + ", " + beta);
        this.minCutoffHz = minCutoffHz;
        this.beta = beta;
    }

    /** Filters the sample taken at {@code seconds}; times must increase (a repeated time returns the last output). */
    public PixelPoint filter(PixelPoint p, double seconds) {
        if (!primed) {
            reset(p, seconds);
            return p;
        }
        double dt = seconds - lastSeconds;
        if (!(dt > 0)) return new PixelPoint(x, y);
        lastSeconds = seconds;
        double aD = alpha(DERIVATIVE_CUTOFF_HZ, dt);
        dx += aD * ((p.x() - x) / dt - dx);
        dy += aD * ((p.y() - y) / dt - dy);
        double cutoff = minCutoffHz + beta * Math.hypot(dx, dy);
        double a = alpha(cutoff, dt);
        x += a * (p.x() - x);
        y += a * (p.y() - y);
        return new PixelPoint(x, y);
    }

    /** Starts again at rest at {@code p}. */
    public void reset(PixelPoint p, double seconds) {
        x = p.x();
        y = p.y();
        dx = dy = 0;
        lastSeconds = seconds;
        primed = true;
    }

    private static double alpha(double cutoffHz, double dt) {
        double tau = 1 / (2 * Math.PI * cutoffHz);
        return 1 / (1 + tau / dt);
    }
}
