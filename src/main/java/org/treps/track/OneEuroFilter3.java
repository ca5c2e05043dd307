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
    private Vec value, velocity = Vec.ZERO, raw, rawVelocity = Vec.ZERO;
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
        // the paper's derivative (from the last output) drives the cutoff; it runs ahead of the true speed by the
        // output's lag over dt, so the speed that extrapolates comes from consecutive samples, low-passed alike
        Vec measured = p.minus(value).times(1 / dt);
        velocity = velocity.plus(measured.minus(velocity).times(aD));
        rawVelocity = rawVelocity.plus(p.minus(raw).times(1 / dt).minus(rawVelocity).times(aD));
        raw = p;
        double a = alpha(minCutoffHz + beta * velocity.length(), dt);
        value = value.plus(p.minus(value).times(a));
        return value;
    }

    /** The speed estimate, metres per second (zero at rest or before two samples): the samples' own, low-passed at 1 Hz. */
    public Vec velocity() { return rawVelocity; }

    /** The last output, or null before the first sample. */
    public Vec value() { return value; }

    public void reset(Vec p, double seconds) {
        value = raw = p;
        velocity = rawVelocity = Vec.ZERO;
        lastSeconds = seconds;
    }

    private static double alpha(double cutoffHz, double dt) {
        return 1 / (1 + 1 / (2 * Math.PI * cutoffHz * dt));
    }
}
