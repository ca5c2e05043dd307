package org.treps.render.viewer;

import org.jogamp.java3d.View;

/** How many frames a viewer has drawn, by Java 3D's own count; a kiosk turns it into a frame rate for its log. */
public final class FrameCounter {
    private FrameCounter() {}

    /**
     * Frames shown so far: by the screen that scales {@code viewer}'s frames when one does (frames put on screen, not
     * frames rendered), else by the view of its canvas; 0 before the view is attached.
     */
    public static long framesDrawn(CanvasViewer viewer) {
        java.util.function.LongSupplier shown = viewer.framesShownCounter();
        if (shown != null) return shown.getAsLong();
        View view = viewer.canvas().getView();
        return view == null ? 0 : view.getFrameNumber();
    }
}
