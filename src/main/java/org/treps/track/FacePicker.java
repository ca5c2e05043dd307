package org.treps.track;

import java.util.Comparator;
import java.util.List;

/**
 * Chooses the viewer's face among a frame's detections. Only one viewer drives the view, so the largest face
 * wins; but once a face is tracked, a candidate far from it or of a very different size (a poster, a passer-by,
 * a one-frame false positive in the background) must persist for several frames before it takes the track over.
 * Not thread-safe.
 */
public final class FacePicker {
    /** A plausible next box lies within this many face widths of the tracked one... */
    static final double MAX_JUMP_WIDTHS = 0.75;
    /** ...and is at most this much larger or smaller. */
    static final double MAX_SIZE_RATIO = 1.5;
    /** Frames an implausible candidate must be seen in a row before it replaces the track. */
    static final int FRAMES_TO_SWITCH = 3;

    private final double forgetSeconds;
    private Box track;
    private double trackSeconds;
    private Box challenger;
    private int challengerFrames;

    /** @param forgetSeconds after this long without the tracked face, any face is accepted at once */
    public FacePicker(double forgetSeconds) {
        this.forgetSeconds = forgetSeconds;
    }

    /** The chosen face, or null when there is none or only implausible ones this frame. */
    public FaceCandidate pick(List<FaceCandidate> candidates, double seconds) {
        if (candidates.isEmpty()) return null;
        Comparator<FaceCandidate> bySize = Comparator.comparingDouble(c -> c.box().area());
        if (track == null || seconds - trackSeconds > forgetSeconds)
            return accept(candidates.stream().max(bySize).orElseThrow(), seconds);
        FaceCandidate best = candidates.stream().filter(c -> plausible(track, c.box())).max(bySize).orElse(null);
        if (best != null) return accept(best, seconds);
        FaceCandidate other = candidates.stream().max(bySize).orElseThrow();
        if (challenger != null && plausible(challenger, other.box())) challengerFrames++;
        else challengerFrames = 1;
        challenger = other.box();
        return challengerFrames >= FRAMES_TO_SWITCH ? accept(other, seconds) : null;
    }

    /** Forgets the tracked face (the user chose "set centre here", or the source changed). */
    public void reset() {
        track = challenger = null;
        challengerFrames = 0;
    }

    private FaceCandidate accept(FaceCandidate c, double seconds) {
        track = c.box();
        trackSeconds = seconds;
        challenger = null;
        challengerFrames = 0;
        return c;
    }

    static boolean plausible(Box from, Box to) {
        double jump = Math.hypot(to.centreX() - from.centreX(), to.centreY() - from.centreY());
        double ratio = Math.sqrt(to.area() / from.area());
        return jump <= MAX_JUMP_WIDTHS * from.width() && ratio <= MAX_SIZE_RATIO && ratio >= 1 / MAX_SIZE_RATIO;
    }
}
