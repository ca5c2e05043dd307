package org.treps.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * Chooses the visitor who owns the view among a frame's detections. Only one visitor drives the view, and in a
 * gallery several stand in front of it, so ownership is sticky: the owner keeps the view while they are seen
 * (followed from frame to frame by position and size); another face takes over only when it has been clearly
 * larger ({@value #CLEARLY_LARGER} times the owner's width, so nearer) for {@value #TAKE_OVER_SECONDS} s in a row,
 * or when the owner has been gone for {@value #OWNER_GONE_SECONDS} s. A passer-by walking close to the camera, a
 * poster, or a one-frame false face cannot grab the canvas. With no owner the largest face is taken.
 * <p>
 * Portraits are scenery. Every face is followed as a track, and a face is a visitor once it has been seen to move:
 * its box drifting, in position or size, beyond the detector's noise over the last {@value BoxDrift#WINDOW_SECONDS} s
 * ({@link BoxDrift}). A face not yet seen to move cannot take the view from anyone; it may own an empty room only in
 * its first {@value #SCENERY_SECONDS} s (while the drift test gathers its frames, so a visitor is not held back),
 * after which it is scenery: it owns nothing, and an owner that turns out to be scenery (a portrait that got the view
 * at start-up) loses it, until it moves. A visitor who moved once and then stands still keeps the view. Where scenery
 * was is remembered (up to {@value #SCENERY_PLACES} places) after its track is forgotten, so a portrait that a visitor
 * hid for a while is scenery again from the frame it reappears, without another {@value #SCENERY_SECONDS} s of owning
 * the empty room. Not thread-safe.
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
    /**
     * A face not seen to move for this long since first seen is scenery. At 30 fps a portrait owns an empty room for
     * its first six frames, 0.2 s (the limit for a false owner; 0.2 itself would let a seventh in, as frame
     * times fall a little short of a 30th); the drift test has its {@value BoxDrift#MIN_SAMPLES} frames by then, and
     * the slowest visitors of the busy-room replays (0.4 px a frame) are seen to move 6-8 frames after first found.
     */
    static final double SCENERY_SECONDS = 0.18;
    /** A face unseen for this long is forgotten (a portrait missed for a few frames keeps its history). */
    static final double FORGET_SECONDS = 2.0;
    /** A new face is where scenery was when its centre is within this many widths of the place... */
    static final double PLACE_WIDTHS = 0.15;
    /** ...and its width within this factor (a still portrait's box jitters by 4% of its width, 7% in size). */
    static final double PLACE_SIZE_RATIO = 1.25;
    /** How many places where scenery was seen are remembered (the oldest goes first). */
    static final int SCENERY_PLACES = 16;

    /** One face followed across frames: when it was first seen, where and when last, and whether it ever moved. */
    private static final class Track {
        final double firstSeen;
        final BoxDrift drift = new BoxDrift();
        Box last;
        double lastSeen;
        boolean moved;

        Track(Box first, double seconds) {
            this(first, seconds, seconds);
        }

        /** A track whose stillness is counted from {@code stillSince} (earlier than now for a remembered portrait). */
        Track(Box first, double stillSince, double seconds) {
            last = first;
            firstSeen = stillSince;
            lastSeen = seconds;
            drift.add(first, seconds);
        }

        void seen(Box b, double seconds) {
            last = b;
            lastSeen = seconds;
            drift.add(b, seconds);
            moved |= drift.drifted();
        }

        boolean scenery() { return !moved && lastSeen - firstSeen >= SCENERY_SECONDS - 1e-9; }
    }

    private final List<Track> tracks = new ArrayList<>();
    private final List<Box> sceneryPlaces = new ArrayList<>();
    private Box owner;
    private double ownerSeen;
    private Box challenger;
    private double challengerSince, challengerSeen;

    /** The owner's face this frame, or null when the owner is not seen (and has not been replaced). */
    public FaceCandidate pick(List<FaceCandidate> candidates, double seconds) {
        Map<FaceCandidate, Track> track = follow(candidates, seconds);
        List<FaceCandidate> visitors = candidates.stream().filter(c -> !track.get(c).scenery()).toList();
        Comparator<FaceCandidate> bySize = Comparator.comparingDouble(c -> c.box().area());
        if (owner != null && seconds - ownerSeen < OWNER_GONE_SECONDS) {
            Box last = owner;
            FaceCandidate mine = candidates.stream().filter(c -> plausible(last, c.box()))
                    .min(Comparator.comparingDouble(c -> jump(last, c.box()))).orElse(null);
            if (mine == null || !track.get(mine).scenery()) return keepOrHandOver(mine, visitors, track, seconds);
            owner = null;   // the owner never moved since first seen: a portrait that had the view, which it now loses
        }
        FaceCandidate largest = visitors.stream().max(bySize).orElse(null);
        return largest == null ? null : own(largest, seconds);
    }

    /** The owner's last box (while they own the view, seen or briefly not), or null; for a detector to keep following. */
    public Box owner() { return owner; }

    /** Forgets the owner and every face's history (the user chose "set centre here", or the source changed). */
    public void reset() {
        owner = challenger = null;
        tracks.clear();
        sceneryPlaces.clear();
    }

    /** The owner kept ({@code mine}, or null while unseen), unless a moving, clearly larger visitor has waited long enough. */
    private FaceCandidate keepOrHandOver(FaceCandidate mine, List<FaceCandidate> visitors, Map<FaceCandidate, Track> track, double seconds) {
        double ownerWidth = mine != null ? mine.box().width() : owner.width();
        FaceCandidate rival = visitors.stream().filter(c -> c != mine && c.box().width() >= CLEARLY_LARGER * ownerWidth)
                .max(Comparator.comparingDouble(c -> c.box().area())).orElse(null);
        if (rival == null) {
            // a frame without the rival is a dropout until the gap runs out: clearing it here let a single missed
            // detection restart the challenger's second, so at 30 fps a real nearer visitor almost never got through
            if (challenger != null && seconds - challengerSeen > CHALLENGER_GAP_SECONDS) challenger = null;
        } else if (challenger != null && seconds - challengerSeen <= CHALLENGER_GAP_SECONDS && plausible(challenger, rival.box())) {
            challenger = rival.box();
            challengerSeen = seconds;
            // a face that has not moved yet is not known to be a visitor: it may own an empty room, but not take the view
            if (seconds - challengerSince >= TAKE_OVER_SECONDS - 1e-9 && track.get(rival).moved) return own(rival, seconds);
        } else {
            challenger = rival.box();
            challengerSince = challengerSeen = seconds;
        }
        if (mine == null) return null;
        owner = mine.box();
        ownerSeen = seconds;
        return mine;
    }

    /** Each candidate's track: the nearest plausible one from earlier frames (largest faces first), or a new one. */
    private Map<FaceCandidate, Track> follow(List<FaceCandidate> candidates, double seconds) {
        tracks.removeIf(t -> {
            boolean gone = seconds - t.lastSeen > FORGET_SECONDS;
            if (gone && t.scenery()) remember(t.last);
            return gone;
        });
        Map<FaceCandidate, Track> out = new IdentityHashMap<>();
        List<Track> free = new ArrayList<>(tracks);
        candidates.stream().sorted(Comparator.comparingDouble((FaceCandidate c) -> c.box().area()).reversed()).forEach(c -> {
            Track t = free.stream().filter(k -> plausible(k.last, c.box())).min(Comparator.comparingDouble(k -> jump(k.last, c.box()))).orElse(null);
            if (t == null) tracks.add(t = newTrack(c.box(), seconds));
            else {
                free.remove(t);
                t.seen(c.box(), seconds);
            }
            out.put(c, t);
        });
        return out;
    }

    /** A new face: scenery at once if it is where scenery was (it must move to be a visitor), else unknown. */
    private Track newTrack(Box b, double seconds) {
        boolean whereSceneryWas = sceneryPlaces.stream().anyMatch(place -> still(place, b));
        return whereSceneryWas ? new Track(b, seconds - SCENERY_SECONDS, seconds) : new Track(b, seconds);
    }

    private void remember(Box place) {
        sceneryPlaces.removeIf(known -> still(known, place));
        if (sceneryPlaces.size() == SCENERY_PLACES) sceneryPlaces.remove(0);
        sceneryPlaces.add(place);
    }

    /** Whether {@code b} lies where scenery was at {@code place}: within the jitter of a still box and a portrait's hanging. */
    private static boolean still(Box place, Box b) {
        double ratio = b.width() / place.width();
        return jump(place, b) <= PLACE_WIDTHS * place.width() && ratio <= PLACE_SIZE_RATIO && ratio >= 1 / PLACE_SIZE_RATIO;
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
