package org.treps.track;

import java.util.Comparator;
import java.util.List;

/**
 * Chooses the visitor who owns the view among a frame's detections. Only one visitor drives the view, and in a
 * gallery several stand in front of it, so ownership is sticky: the owner keeps the view while they are seen
 * (followed from frame to frame by position and size); another face takes over only when it has been clearly
 * larger ({@value #CLEARLY_LARGER} times the owner's width, so nearer) for {@value #TAKE_OVER_SECONDS} s in a row,
 * or when the owner has been gone for {@value #OWNER_GONE_SECONDS} s. A passer-by walking close to the camera, a
 * poster, or a one-frame false face cannot grab the canvas. With no owner the largest face is taken. Not thread-safe.
 */
public final class FacePicker {
    /** A plausible next box of the same face lies within this many face widths of the last one... */
    static final double MAX_JUMP_WIDTHS = 0.75;
    /** ...and is at most this much larger or smaller. */
    static final double MAX_SIZE_RATIO = 1.5;
    /** A challenger must be at least this much wider than the owner... */
    static final double CLEARLY_LARGER = 1.25;
    /** ...for this long without a break... */
    static final double TAKE_OVER_SECONDS = 1.0;
    /** ...unless the owner has not been seen for this long, when any face may own the view. */
    static final double OWNER_GONE_SECONDS = 0.5;
    /** A challenger unseen for longer than this starts its second again (a detector dropout is shorter). */
    static final double CHALLENGER_GAP_SECONDS = 0.2;

    private Box owner;
    private double ownerSeen;
    private Box challenger;
    private double challengerSince, challengerSeen;

    /** The owner's face this frame, or null when the owner is not seen (and has not been replaced). */
    public FaceCandidate pick(List<FaceCandidate> candidates, double seconds) {
        Comparator<FaceCandidate> bySize = Comparator.comparingDouble(c -> c.box().area());
        if (owner == null || seconds - ownerSeen >= OWNER_GONE_SECONDS) {
            FaceCandidate largest = candidates.stream().max(bySize).orElse(null);
            return largest == null ? null : own(largest, seconds);
        }
        Box last = owner;
        FaceCandidate mine = candidates.stream().filter(c -> plausible(last, c.box()))
                .min(Comparator.comparingDouble(c -> jump(last, c.box()))).orElse(null);
        double ownerWidth = mine != null ? mine.box().width() : last.width();
        FaceCandidate rival = candidates.stream().filter(c -> c != mine && c.box().width() >= CLEARLY_LARGER * ownerWidth)
                .max(bySize).orElse(null);
        if (rival == null) {
            // a frame without the rival is a dropout until the gap runs out: clearing it here let a single missed
            // detection restart the challenger's second, so at 30 fps a real nearer visitor almost never got through
            if (challenger != null && seconds - challengerSeen > CHALLENGER_GAP_SECONDS) challenger = null;
        } else if (challenger != null && seconds - challengerSeen <= CHALLENGER_GAP_SECONDS && plausible(challenger, rival.box())) {
            challenger = rival.box();
            challengerSeen = seconds;
            if (seconds - challengerSince >= TAKE_OVER_SECONDS - 1e-9) return own(rival, seconds);
        } else {
            challenger = rival.box();
            challengerSince = challengerSeen = seconds;
        }
        if (mine == null) return null;
        owner = mine.box();
        ownerSeen = seconds;
        return mine;
    }

    /** Forgets the owner (the user chose "set centre here", or the source changed). */
    public void reset() {
        owner = challenger = null;
    }

    private FaceCandidate own(FaceCandidate c, double seconds) {
        owner = c.box();
        ownerSeen = seconds;
        challenger = null;
        return c;
    }

    private static double jump(Box from, Box to) {
        return Math.hypot(to.centreX() - from.centreX(), to.centreY() - from.centreY());
    }

    static boolean plausible(Box from, Box to) {
        double ratio = Math.sqrt(to.area() / from.area());
        return jump(from, to) <= MAX_JUMP_WIDTHS * from.width() && ratio <= MAX_SIZE_RATIO && ratio >= 1 / MAX_SIZE_RATIO;
    }
}
