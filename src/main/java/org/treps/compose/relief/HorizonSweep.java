package org.treps.compose.relief;

/**
 * One azimuth of {@link HorizonBaker}'s bake, fed one row of heights at a time in sweep order: from the row the
 * azimuth looks away from ({@link #firstRow}) to the other end. The bake of a whole map and a caller that holds only
 * a band of rows (the web export of a large canvas) run the same steps in the same order, so their bytes agree.
 * Lines that cross rows keep one small hull each between rows; a row's own lines start afresh every row.
 */
public final class HorizonSweep {
    private final int width, height, dx, dy;
    private final double scale;
    private final HorizonBaker.Hull rowHull = new HorizonBaker.Hull();
    private final HorizonBaker.Hull[] hulls;
    private int r;

    /** The sweep of azimuth {@code k} (0..7, {@link HorizonMap}) over a {@code width x height} map when a height of 1 stands {@code depthPx} pixels. */
    public HorizonSweep(int width, int height, double depthPx, int k) {
        this.width = width;
        this.height = height;
        this.dx = HorizonMap.STEPS[k][0];
        this.dy = HorizonMap.STEPS[k][1];
        this.scale = depthPx / Math.hypot(dx, dy);
        this.hulls = dy == 0 ? null : new HorizonBaker.Hull[width + height];
    }

    /** Whether the sweep runs from the last row up (azimuths that look down the image) rather than from the first down. */
    public boolean bottomUp() { return dy > 0; }

    /** The row the sweep takes first. */
    public int firstRow() { return bottomUp() ? height - 1 : 0; }

    /** The row {@link #next} takes now. */
    public int row() { return bottomUp() ? height - 1 - r : r; }

    /**
     * Bakes the row {@link #row()}: its heights {@code heights[from .. from + width)} in, its encoded horizons into
     * {@code out[to .. to + width)}.
     */
    public void next(float[] heights, int from, byte[] out, int to) {
        if (r >= height) throw new IllegalStateException("the sweep has taken all " + height + " rows");
        if (dy == 0) {
            rowHull.clear();
            // walk the row against its direction, from the end the horizon looks towards
            for (int s = 0; s < width; s++) {
                int x = dx > 0 ? width - 1 - s : s;
                out[to + x] = rowHull.add(-s, heights[from + x] * scale);
            }
        } else {
            int y = row();   // t = -r: the position along every line, decreasing away from the far end
            for (int x = 0; x < width; x++) {
                int line = dx == 0 ? x : dx == dy ? x - y + height - 1 : x + y;
                HorizonBaker.Hull hull = hulls[line];
                if (hull == null) hulls[line] = hull = new HorizonBaker.Hull();
                out[to + x] = hull.add(-r, heights[from + x] * scale);
            }
        }
        r++;
    }
}
