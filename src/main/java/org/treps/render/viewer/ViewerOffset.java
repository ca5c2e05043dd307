package org.treps.render.viewer;

/**
 * Where the viewer's head is relative to the canvas centre, in normalised window units: x -1 (left edge)
 * to 1 (right edge), y -1 (top) to 1 (bottom), as a head tracker sees it after mirroring; a tracked eye may stand
 * beyond the edges (up to {@value #LIMIT} half-widths). {@code z} is the eye's distance from the window plane in
 * window widths when the tracker knows it (a true window, off-axis), else NaN: the viewer's own eye distance.
 */
public record ViewerOffset(double x, double y, double z) {
    public static final ViewerOffset CENTRE = new ViewerOffset(0, 0);
    static final double LIMIT = 4;

    public ViewerOffset {
        x = Math.max(-LIMIT, Math.min(LIMIT, x));
        y = Math.max(-LIMIT, Math.min(LIMIT, y));
        if (!(Double.isNaN(z) || z > 0 && Double.isFinite(z))) throw new IllegalArgumentException("the eye distance must be positive, was " + z);
    }

    /** An offset within the window, -1..1 each way, at the viewer's own eye distance. */
    public ViewerOffset(double x, double y) {
        this(Math.max(-1, Math.min(1, x)), Math.max(-1, Math.min(1, y)), Double.NaN);
    }

    /** Supplies the latest offset; polled once per frame on the renderer's thread, so it must not block. */
    @FunctionalInterface
    public interface Source {
        ViewerOffset current();
    }

    /**
     * A source that says when it has a new offset, so that the viewer draws on change instead of polling it every
     * frame of a free-running view (an event waits less, and the renderer leaves the cores to the tracker).
     */
    public interface Notifying extends Source {
        /** {@code changed} is to be called (any thread, it never blocks) on each new offset; replaces an earlier one. */
        void whenChanged(Runnable changed);
    }
}
