package org.treps.track;

/**
 * How far along one camera's ray a visitor's eye is, while that camera alone sees them: a constant-speed Kalman filter
 * over the face-size ranges (the range and its rate). Each frame's face-size range is trusted as much as the face's
 * width in pixels allows; a walker's range speed changes by about {@value #WALK_ACCELERATION} m/s in a second and never
 * exceeds {@value #WALK_SPEED_MPS} m/s; a face size more than {@value #OUTLIER_SD} standard deviations off counts only
 * that far. Not thread-safe.
 */
final class RangeFilter {
    /** The range's change of speed a walking visitor makes, as white-noise acceleration (m/s^2 over a second). */
    static final double WALK_ACCELERATION = 1.0;
    /**
     * A visitor in a gallery walks at most this fast (a brisk adult walk is about 1.5 m/s): a run of long or short face
     * sizes may not be read as the visitor striding away or towards the camera faster than that.
     */
    static final double WALK_SPEED_MPS = 1.5;
    /** A face-size range further than this many standard deviations from the prediction counts only that far. */
    static final double OUTLIER_SD = 3;

    private int camera = -1;
    private double range, rate, pRR = Double.NaN, pRV, pVV;

    /** The camera whose ray the range runs along, or -1 when no camera alone has placed the visitor since the last triangulation. */
    int camera() { return camera; }

    double range() { return range; }

    double rate() { return rate; }

    /** Starts along {@code camera}'s ray at {@code range} (m) and {@code rate} (m/s), known to these standard deviations. */
    void start(int camera, double range, double rate, double rangeSd, double rateSd) {
        this.camera = camera;
        this.range = range;
        this.rate = clamp(rate, WALK_SPEED_MPS);
        pRR = rangeSd * rangeSd;
        pRV = 0;
        pVV = rateSd * rateSd;
    }

    /** Moves onto another camera's ray at where the visitor is expected: the eye is no better known for a change of camera. */
    void switchTo(int camera, double range, double rate) {
        this.camera = camera;
        this.range = range;
        this.rate = clamp(rate, WALK_SPEED_MPS);
    }

    /** Forgets the ray (the visitor was triangulated again). */
    void stop() { camera = -1; }

    /** Carries the range on by {@code dt} seconds and takes a face-size range {@code measured} known to {@code sd}. */
    void update(double dt, double measured, double sd) {
        predict(dt);
        double innovationVar = pRR + sd * sd, limit = OUTLIER_SD * Math.sqrt(innovationVar);
        double miss = clamp(measured - range, limit);
        double kR = pRR / innovationVar, kV = pRV / innovationVar;
        range += kR * miss;
        rate = clamp(rate + kV * miss, WALK_SPEED_MPS);
        double rr = (1 - kR) * pRR, rv = (1 - kR) * pRV, vv = pVV - kV * pRV;
        pRR = rr;
        pRV = rv;
        pVV = vv;
    }

    /** Carries the range on by {@code dt} seconds with no measurement (a face whose size cannot be trusted). */
    void predict(double dt) {
        double q = WALK_ACCELERATION * WALK_ACCELERATION;
        range += rate * dt;
        double rr = pRR + 2 * dt * pRV + dt * dt * pVV + q * dt * dt * dt / 3;
        double rv = pRV + dt * pVV + q * dt * dt / 2;
        pVV += q * dt;
        pRR = rr;
        pRV = rv;
    }

    private static double clamp(double x, double limit) { return Math.max(-limit, Math.min(limit, x)); }
}
