package org.treps.mesh;

import org.treps.model.HeightMap;

/**
 * The points a mesh may use and is measured at, in pixel units with y up: every pixel centre, plus the
 * canvas edge. Along x the nodes are 0, 0.5, 1.5, ..., w - 0.5, w (w + 2 of them), along y likewise, so
 * node (i, j) for 1 &le; i &le; w, 1 &le; j &le; h is the centre of pixel (i - 1, h - j) and the others lie
 * on the canvas edge, where they take the height of the nearest pixel centre (no extrapolation).
 */
final class HeightNodes {
    final int w;
    final int h;
    private final float[] heights;

    HeightNodes(HeightMap map) {
        this.w = map.width();
        this.h = map.height();
        this.heights = map.data();
    }

    int columns() { return w + 2; }
    int rows() { return h + 2; }

    double x(int i) { return i == 0 ? 0 : i == w + 1 ? w : i - 0.5; }
    double y(int j) { return j == 0 ? 0 : j == h + 1 ? h : j - 0.5; }

    /** The height (0..1) at node (i, j): its pixel's, or the nearest pixel's on the edge. */
    float z(int i, int j) {
        int c = Math.min(Math.max(i - 1, 0), w - 1);
        int r = Math.min(Math.max(h - j, 0), h - 1);
        return heights[r * w + c];
    }

    /** Where row j's heights start in {@link #heights()}: its pixel row, or the nearest one on the edge. */
    int rowOffset(int j) { return Math.min(Math.max(h - j, 0), h - 1) * w; }

    /** The map's heights, row-major from the top row; not to be modified. */
    float[] heights() { return heights; }
}
