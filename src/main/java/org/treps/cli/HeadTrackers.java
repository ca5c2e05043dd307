package org.treps.cli;

import java.util.function.IntFunction;
import org.treps.render.viewer.ViewerOffset;

/**
 * Where {@code kiosk} gets head-tracker offsets. The tracker lives in org.treps.track; the lead wires it here in
 * one place, e.g. {@code HeadTrackers.camera = index -> HeadTracker.open(index)}, returning null when the camera
 * cannot be opened. A returned source that is also AutoCloseable is closed when the kiosk ends.
 */
public final class HeadTrackers {
    /** Opens camera N as a viewer-offset source, or returns null; null itself until wired. */
    public static volatile IntFunction<ViewerOffset.Source> camera;

    private HeadTrackers() {}

    static ViewerOffset.Source open(int index) {
        IntFunction<ViewerOffset.Source> c = camera;
        return c == null ? null : c.apply(index);
    }
}
