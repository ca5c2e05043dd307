package org.treps.compose;

import org.treps.model.HeightMap;

/** Sees the canvas height while strokes are still being composed (a GUI preview). Called on the building thread. */
@FunctionalInterface
public interface LiveView {
    /** @param partial a copy the receiver may keep */
    void update(HeightMap partial, long strokesDone, long strokesTotal);

    /**
     * Whether {@link #update} would use the canvas after {@code strokesDone} strokes now: the compositor copies the
     * canvas (3 MB for the sample, every few hundred strokes) only when it would. By default always.
     */
    default boolean wants(long strokesDone, long strokesTotal) { return true; }

    LiveView NONE = (partial, done, total) -> {};
}
