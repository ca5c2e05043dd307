package org.treps.track;

import org.treps.track.WindowEye.Vec;

/**
 * The One Euro filter ({@link OneEuroFilter}) for a point in metres: one cutoff for all three axes, driven by the
 * point's speed, and that speed's estimate (the filter's derivative) for extrapolating a camera's older frame to the
 * time of a newer one. Not thread-safe.
 */
public final class OneEuroFilter3 {
    private static final double DERIVATIVE_CUTOFF_HZ = 1.0;
    private final double minCutoffHz, beta;
    private Vec value, velocity = Vec.ZERO;
    private double lastSeconds;

    /**
     * @param minCutoffHz cutoff at rest, Hz
     * @param beta        cutoff increase per metre/second of speed
     */
    public OneEuroFilter3(double minCutoffHz, double beta) {
        if (!(minCutoffHz > 0) || !(beta >= 0)) throw new IllegalArgumentException("need minCutoff > 0 and beta >= 0, was " + minCutoffHz + ", " + beta);
        this.minCutoffHz = minCutoffHz;
        this.beta = beta;
    }

    /** Filters the sample taken at {@code seconds}; a repeated or earlier time returns the last output. */
    public Vec filter(Vec p, double seconds) {
        if (value == null) {
            reset(p, seconds);
            return p;
        }
        double dt = seconds - lastSeconds;
        if (!(dt > 0)) return value;
        lastSeconds = seconds;
        double aD = alpha(DERIVATIVE_CUTOFF_HZ, dt);
        Vec measured = p.minus(value).times(1 / dt);
        velocity = velocity.plus(measured.minus(velocity).times(aD));
        double a = alpha(minCutoffHz + beta * velocity.length(), dt);
        value = value.plus(p.minus(value).times(a));
        return value;
    }

    /** The speed estimate, metres per second (zero at rest or before two samples). */
    public Vec velocity() { return velocity; }

    /** The last output, or null before the first sample. */
    public Vec value() { return value; }

    public void reset(Vec p, double seconds) {
        value = p;
        velocity = Vec.ZERO;
        lastSeconds = seconds;
    }

    private static double alpha(double cutoffHz, double dt) {
        return 1 / (1 + 1 / (2 * Math.PI * cutoffHz * dt));
    }
}
