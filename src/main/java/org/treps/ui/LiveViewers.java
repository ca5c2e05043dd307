package org.treps.ui;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.viewer.CanvasViewer;

/**
 * The Java 3D viewers opened from a tab and still open: a build of the tab shows its canvas growing in them, and
 * its finished maps. Any thread: builds hand maps over from their own threads while windows open and close.
 */
final class LiveViewers {
    private final List<CanvasViewer> open = new CopyOnWriteArrayList<>();
    private final AtomicInteger handed = new AtomicInteger();

    void add(CanvasViewer v) { open.add(v); }

    void remove(CanvasViewer v) { open.remove(v); }

    boolean any() { return !open.isEmpty(); }

    /**
     * Hands {@code normals} (with {@code colour}) to every viewer that shows a canvas of that size. {@code growing}: a
     * live frame of a build under way, shown at the viewers' reduced live resolution.
     */
    void show(RgbaImage colour, NormalMap normals, boolean growing) {
        for (CanvasViewer v : open) {
            try {
                if (growing) v.showGrowing(colour, normals);
                else v.setMaps(colour, normals);
                handed.incrementAndGet();
            } catch (RuntimeException e) {
                // a viewer of maps of another size, or one closing just now, keeps what it shows
                UiLog.get().fine("live viewer skipped a frame: " + e.getMessage());
            }
        }
    }

    /** How many maps have been handed to the viewers (tests). */
    int handed() { return handed.get(); }
}
