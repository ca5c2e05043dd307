package org.treps.render.viewer;

import java.awt.image.BufferedImage;

/** Off-screen frames drawn until one shows the viewer's current state, read back from GL ({@link DrawnFrame}). */
final class FramesShowingState {
    private FramesShowingState() {}

    /**
     * How many off-screen frames {@link CanvasViewer#renderCurrentView} draws at most before it calls the canvas
     * stuck. A change a frame's work makes from the caller's thread reaches GL through Java 3D's update threads,
     * normally in the next frame and, on a loaded or cold machine, a frame or two later; never dozens.
     */
    static final int FRAMES_TO_SHOW_A_CHANGE = 20;

    /**
     * For an off-screen canvas: renders frames until one was drawn with the state the viewer sets now (the offset's
     * eye and highlight viewer, the lights, the relief's program: every uniform, read back from GL by
     * {@link CanvasViewer#lastDrawnFrame}) and returns that frame, without assuming how many frames the change takes.
     *
     * @throws IllegalStateException when {@value #FRAMES_TO_SHOW_A_CHANGE} frames in a row showed something else
     */
    static BufferedImage render(CanvasViewer viewer) {
        String mismatch = null;
        for (int i = 0; i < FRAMES_TO_SHOW_A_CHANGE; i++) {
            BufferedImage image = viewer.renderOffScreen();
            DrawnFrame drawn = viewer.lastDrawnFrame();
            if (drawn == null) throw new IllegalStateException("the canvas records no drawn frames (not one from Canvases.offScreen)");
            mismatch = drawn.mismatch(viewer.uniformsNow());
            if (mismatch == null) return image;
        }
        throw new IllegalStateException(FRAMES_TO_SHOW_A_CHANGE + " frames in a row were drawn with an earlier state: " + mismatch);
    }
}
