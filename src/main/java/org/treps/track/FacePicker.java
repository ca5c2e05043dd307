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
 * Portraits are scenery. Every face is followed as a track from where it was first seen; one that has not moved
 * beyond the detector's noise ({@value #STILL_WIDTHS} of its width, or {@value #STILL_SIZE_RATIO} times its size)
 * is not yet known to be a visitor, so it cannot take the view from anyone, and after {@value #SCENERY_SECONDS} s it
 * is scenery: it owns nothing, not even an empty room, and an owner that turns out to be scenery (a portrait that
 * got the view at start-up) loses it. A visitor who moved once and then stands still keeps the view. Where scenery
 * was is remembered (up to {@value #SCENERY_PLACES} places) after its track is forgotten, so a portrait that a visitor
 * hid for a while is scenery again from the frame it reappears, not after another {@value #SCENERY_SECONDS} s of
 * owning the empty room. Not thread-safe.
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
    /** A face has moved when its box centre is this many of its widths from where it was first seen... */
    static final double STILL_WIDTHS = 0.15;
    /** ...or its width has changed by this factor (a still portrait's box jitters by 4% of its width, 7% in size). */
    static final double STILL_SIZE_RATIO = 1.25;
    /** A face that has not moved for this long since first seen is scenery. */
    static final double SCENERY_SECONDS = 3.0;
    /** A face unseen for this long is forgotten (a portrait missed for a few frames keeps its history). */
    static final double FORGET_SECONDS = 2.0;
    /** How many places where scenery was seen are remembered (the oldest goes first). */
    static final int SCENERY_PLACES = 16;

    /** One face followed across frames: where and when it was first seen, where last, and whether it ever moved. */
    private static final class Track {
        final Box first;
        final double firstSeen;
        Box last;
        double lastSeen;
        boolean moved;

        Track(Box first, double seconds) {
            this(first, seconds, seconds);
        }

        /** A track whose stillness is counted from {@code stillSince} (earlier than now for a remembered portrait). */
        Track(Box first, double stillSince, double seconds) {
            this.first = last = first;
            firstSeen = stillSince;
            lastSeen = seconds;
        }

        void seen(Box b, double seconds) {
            last = b;
            lastSeen = seconds;
            moved |= !still(first, b);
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

    /** Whether {@code b} lies where {@code from} was, within the detector's noise. */
    private static boolean still(Box from, Box b) {
        double ratio = b.width() / from.width();
        return jump(from, b) <= STILL_WIDTHS * from.width() && ratio <= STILL_SIZE_RATIO && ratio >= 1 / STILL_SIZE_RATIO;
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
