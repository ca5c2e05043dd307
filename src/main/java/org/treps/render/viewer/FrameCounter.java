package org.treps.render.viewer;

import org.jogamp.java3d.View;

/** How many frames a viewer has drawn, by Java 3D's own count; a kiosk turns it into a frame rate for its log. */
public final class FrameCounter {
    private FrameCounter() {}

    /** Frames drawn so far by the view of {@code viewer}'s canvas; 0 before the view is attached. */
    public static long framesDrawn(CanvasViewer viewer) {
        View view = viewer.canvas().getView();
        return view == null ? 0 : view.getFrameNumber();
    }
}
