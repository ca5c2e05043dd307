package org.treps.ui;

import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * The undoable part of a tab: imported maps that stand in for built ones (null: use the build).
 * Equality is identity of the maps, so comparing two states never compares pixels.
 */
record SurfaceEdits(HeightMap height, NormalMap normal) {
    static final SurfaceEdits NONE = new SurfaceEdits(null, null);

    @Override public boolean equals(Object o) {
        return o instanceof SurfaceEdits s && s.height == height && s.normal == normal;
    }

    @Override public int hashCode() {
        return System.identityHashCode(height) * 31 + System.identityHashCode(normal);
    }
}
