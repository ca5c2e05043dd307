package org.treps.track;

import java.util.Comparator;
import java.util.List;

/**
 * The ownership rules of {@link FacePicker} applied to fused visitors, with distance from the screen for size: the
 * owner keeps the view while any camera sees them; another takes over when clearly nearer
 * ({@link FacePicker#CLEARLY_LARGER} times) for {@link FacePicker#TAKE_OVER_SECONDS} s after having moved, or when the
 * owner has been gone for {@link FacePicker#OWNER_GONE_SECONDS} s; a visitor never seen to move
 * ({@link FusedVisitor#sawBoxes}) is scenery after {@link FacePicker#SCENERY_SECONDS} s. Not thread-safe.
 */
final class FusedOwnership {
    private FusedVisitor owner, challenger;
    private double challengerSince, challengerSeen;

    /** The owner, or null before the first; may be unseen at this moment. */
    FusedVisitor owner() { return owner; }

    void reset() { owner = challenger = null; }

    /**
     * The owner this moment, or null while the owner is unseen (and not yet replaced) or nobody is there.
     *
     * @param seen     the visitors some camera sees at this moment
     * @param followed every visitor still followed (seen or not)
     */
    FusedVisitor pick(List<FusedVisitor> seen, List<FusedVisitor> followed, double now) {
        List<FusedVisitor> eligible = seen.stream().filter(v -> !v.scenery()).toList();
        if (owner != null && !followed.contains(owner)) owner = null;
        if (owner != null && owner.scenery()) owner = null;
        if (owner != null && now - owner.lastSeen < FacePicker.OWNER_GONE_SECONDS) {
            boolean ownerSeen = seen.contains(owner);
            double ownerDistance = owner.raw.length();
            FusedVisitor rival = eligible.stream().filter(v -> v != owner && v.raw.length() * FacePicker.CLEARLY_LARGER <= ownerDistance)
                    .min(Comparator.comparingDouble(v -> v.raw.length())).orElse(null);
            if (rival == null) {
                if (challenger != null && now - challengerSeen > FacePicker.CHALLENGER_GAP_SECONDS) challenger = null;
            } else if (rival == challenger && now - challengerSeen <= FacePicker.CHALLENGER_GAP_SECONDS) {
                challengerSeen = now;
                if (now - challengerSince >= FacePicker.TAKE_OVER_SECONDS - 1e-9 && rival.moved()) return own(rival);
            } else {
                challenger = rival;
                challengerSince = challengerSeen = now;
            }
            return ownerSeen ? owner : null;
        }
        FusedVisitor nearest = eligible.stream().min(Comparator.comparingDouble(v -> v.raw.length())).orElse(null);
        return nearest == null ? null : own(nearest);
    }

    private FusedVisitor own(FusedVisitor v) {
        owner = v;
        challenger = null;
        return v;
    }
}
