package org.treps.track;

/**
 * Turns per-frame eye measurements (or their absence) into a steady eye point: One Euro smoothing while the face
 * is seen; when it is lost, hold the last point, then ease to the centre; when it is found again, glide to it
 * instead of jumping. Not thread-safe.
 */
public final class PoseSmoother {
    /** A gap shorter than this is a detector dropout: the filter simply carries on. */
    static final double DROPOUT_SECONDS = 0.2;
    /** How long the glide back to a re-found face takes. */
    static final double RECOVER_SECONDS = 0.5;

    private final OneEuroFilter filter;
    private final double holdSeconds, easeSeconds;
    private PixelPoint centre;
    private PixelPoint output;
    private TrackState state = TrackState.CENTRED;
    private double lostSince;
    private PixelPoint heldPoint, glideFrom;
    private double glideStart;

    public PoseSmoother(double minCutoffHz, double beta, double holdSeconds, double easeSeconds, PixelPoint centre) {
        this.filter = new OneEuroFilter(minCutoffHz, beta);
        this.holdSeconds = holdSeconds;
        this.easeSeconds = easeSeconds;
        this.centre = centre;
        this.output = centre;
    }

    /** The point for the frame at {@code seconds}; {@code measured} is null when no face was found in it. */
    public PixelPoint update(PixelPoint measured, double seconds) {
        output = measured != null ? found(measured, seconds) : lost(seconds);
        return output;
    }

    public TrackState state() { return state; }

    public PixelPoint output() { return output; }

    /** Moves the rest point (after calibration); a centred point moves with it. */
    public void centre(PixelPoint newCentre) {
        if (state == TrackState.CENTRED) output = newCentre;
        centre = newCentre;
    }

    private PixelPoint found(PixelPoint measured, double seconds) {
        switch (state) {
            case TRACKING -> { return filter.filter(measured, seconds); }
            case HOLDING -> {
                if (seconds - lostSince <= DROPOUT_SECONDS) {
                    state = TrackState.TRACKING;
                    return filter.filter(measured, seconds);
                }
                startGlide(measured, seconds);
            }
            case EASING, CENTRED -> startGlide(measured, seconds);
            case RECOVERING -> { }
        }
        PixelPoint target = filter.filter(measured, seconds);
        double s = smoothstep((seconds - glideStart) / RECOVER_SECONDS);
        if (s >= 1) state = TrackState.TRACKING;
        return glideFrom.towards(target, s);
    }

    private void startGlide(PixelPoint measured, double seconds) {
        filter.reset(measured, seconds);
        glideFrom = output;
        glideStart = seconds;
        state = TrackState.RECOVERING;
    }

    private PixelPoint lost(double seconds) {
        if (state == TrackState.TRACKING || state == TrackState.RECOVERING) {
            state = TrackState.HOLDING;
            lostSince = seconds;
            heldPoint = output;
        }
        if (state == TrackState.CENTRED) return centre;
        double gone = seconds - lostSince;
        if (gone < holdSeconds) return heldPoint;
        double s = easeSeconds > 0 ? smoothstep((gone - holdSeconds) / easeSeconds) : 1;
        if (s >= 1) {
            state = TrackState.CENTRED;
            return centre;
        }
        state = TrackState.EASING;
        return heldPoint.towards(centre, s);
    }

    /** 0 below 0, 1 above 1, an S-curve between: starts and ends without a kick. */
    static double smoothstep(double t) {
        if (t <= 0) return 0;
        if (t >= 1) return 1;
        return t * t * (3 - 2 * t);
    }
}
