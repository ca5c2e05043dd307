package org.treps.render.viewer;

/**
 * Where the viewer's head is relative to the canvas centre, in normalised canvas units: x -1 (left edge)
 * to 1 (right edge), y -1 (top) to 1 (bottom), as a head tracker sees it after mirroring.
 */
public record ViewerOffset(double x, double y) {
    public static final ViewerOffset CENTRE = new ViewerOffset(0, 0);

    public ViewerOffset {
        x = Math.max(-1, Math.min(1, x));
        y = Math.max(-1, Math.min(1, y));
    }

    /** Supplies the latest offset; polled once per frame on the renderer's thread, so it must not block. */
    @FunctionalInterface
    public interface Source {
        ViewerOffset current();
    }
}
