package org.treps.compose;

import org.treps.model.HeightMap;

/** Sees the canvas height while strokes are still being composed (a GUI preview). Called on the building thread. */
@FunctionalInterface
public interface LiveView {
    /** @param partial a copy the receiver may keep */
    void update(HeightMap partial, long strokesDone, long strokesTotal);

    LiveView NONE = (partial, done, total) -> {};
}
