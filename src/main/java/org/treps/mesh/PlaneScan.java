package org.treps.mesh;

/**
 * Finds, for one triangle at a time, the node inside it (closed, corners excluded) farthest from the
 * triangle's plane: the first in row order on a tie, the measure {@link GreedyTriangulator}'s bound rests on.
 *
 * <p>Why it is shaped like this: each row's span comes from the edges' slopes (no division per row), which on
 * the half-pixel grid is exact without testing its ends ({@link #EXACT_SPANS_UP_TO}), so the walk along a row
 * tests nothing but the error. One walk beat a vectorised row maximum followed by a second walk; its running
 * maximum is taken without a branch, on the errors' bits, since on a finished mesh's small triangles the best
 * changes about every other node (measured on C1: the scans of the sample's mesh 0.205 s branchy, 0.18 s
 * branch-free). A corner is always an end of its row's span (a vertex of a convex shape is an end of every
 * chord through it), so corners are cut off the span's ends instead of being tested at every node, and the
 * row of a corner that is alone on it (the lowest or highest, where no edge is level) is not visited at all.
 *
 * <p>{@link #measure} is one method with no calls in its loops: {@code treps mesh} runs on C1 alone, which
 * inlines only small methods and spills every register around a call (docs/performance.md, "Meshes against a
 * native peer"); the row span, the node coordinates and the corner cut are written out in it for that reason.
 *
 * <p>Only the nodes of a given rectangle count: a cell leaves its sides to the seams' bound, so a rounding
 * of the plane there can never choose a seam node (which the neighbouring cell would not get).
 */
final class PlaneScan {
    private final float[] heights;
    private final int w, h;
    private final int iMin, jMin, iMax, jMax;
    private final boolean exactEnds;
    /**
     * Up to this many nodes a side, a row's span from the slopes is exact: a node off an edge lies at least
     * 1 / (4 (n + 1)) from it along the row (the crossing's x is a fraction over twice the edge's height in nodes),
     * far beyond the 1e-7 margin and the slopes' rounding (a few ulps of the canvas width); a node on an edge is
     * inside. Larger maps test each span's ends exactly.
     */
    static final int EXACT_SPANS_UP_TO = 1 << 20;
    /** The bits of the smallest NaN of positive sign; an absolute error's bits reach it only when it is NaN. */
    private static final long NAN_BITS = 0x7FF0000000000001L;
    /** The node found by {@link #measure}, -1 when the triangle holds none but its corners. */
    int node;
    /** Its distance from the plane (0 when there is none). */
    double error;

    /** Measures every node. */
    PlaneScan(HeightNodes nodes) {
        this(nodes, 0, 0, nodes.columns() - 1, nodes.rows() - 1);
    }

    /** Measures the nodes (i, j) with iMin &le; i &le; iMax, jMin &le; j &le; jMax only. */
    PlaneScan(HeightNodes nodes, int iMin, int jMin, int iMax, int jMax) {
        this(nodes, iMin, jMin, iMax, jMax, Math.max(nodes.w, nodes.h) > EXACT_SPANS_UP_TO);
    }

    /** As above; {@code exactEnds} tests each span's end nodes against the edges whatever the map's size. */
    PlaneScan(HeightNodes nodes, int iMin, int jMin, int iMax, int jMax, boolean exactEnds) {
        this.iMin = iMin;
        this.jMin = jMin;
        this.iMax = iMax;
        this.jMax = jMax;
        this.heights = nodes.heights();
        this.w = nodes.w;
        this.h = nodes.h;
        this.exactEnds = exactEnds;
    }

    /**
     * Measures the counter-clockwise triangle (a, b, c), whose corners are nodes ({@link HeightNodes}); the
     * result is in {@link #node} and {@link #error}. Node x (y) is 0 for column (row) 0, i - 0.5 for 1..w, w for w + 1.
     */
    void measure(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz) {
        double ux = bx - ax, uy = by - ay, uz = bz - az;
        double vx = cx - ax, vy = cy - ay, vz = cz - az;
        double det = ux * vy - vx * uy;
        double gx = (uz * vy - vz * uy) / det, gy = (ux * vz - vx * uz) / det;
        // the three edges a->b, b->c, c->a: a node (x, y) is inside when every (q - p) x (node - p) >= 0
        double dxab = bx - ax, dyab = by - ay, dxbc = cx - bx, dybc = cy - by, dxca = ax - cx, dyca = ay - cy;
        // the corners by y, lowest first; the long edge (lowest to highest) bounds one side of every row
        double x0 = ax, y0 = ay, x1 = bx, y1 = by, x2 = cx, y2 = cy, s;
        if (y1 < y0) { s = x0; x0 = x1; x1 = s; s = y0; y0 = y1; y1 = s; }
        if (y2 < y1) { s = x1; x1 = x2; x2 = s; s = y1; y1 = y2; y2 = s; }
        if (y1 < y0) { s = x0; x0 = x1; x1 = s; s = y0; y0 = y1; y1 = s; }
        double longSlope = (x2 - x0) / (y2 - y0);
        double lowSlope = y1 > y0 ? (x1 - x0) / (y1 - y0) : 0;
        double highSlope = y2 > y1 ? (x2 - x1) / (y2 - y1) : 0;
        int w = this.w, h = this.h, cols = w + 2;
        float[] heights = this.heights;
        // the largest error so far as its bits, -1 for none yet: errors are never negative, so their bits order as they do
        long bestBits = -1;
        int found = -1;
        // rows: the first node row at or above y0 to the last at or below y2 (y0, y2 are node rows themselves)
        int j = y0 == 0 ? 0 : y0 == h ? h + 1 : (int) (y0 + 0.5);
        int jEnd = y2 == 0 ? 0 : y2 == h ? h + 1 : (int) (y2 + 0.5);
        // a corner alone on its row (the lowest above a rising edge, the highest below one) holds no other node
        if (y1 > y0) j++;
        if (y2 > y1) jEnd--;
        if (j < jMin) j = jMin;
        if (jEnd > jMax) jEnd = jMax;
        for (; j <= jEnd; j++) {
            double y = j == 0 ? 0 : j == h + 1 ? h : j - 0.5;
            double xLong = x0 + longSlope * (y - y0);
            double xShort = y < y1 ? x0 + lowSlope * (y - y0) : y2 == y1 ? x1 : x1 + highSlope * (y - y1);
            double lo = (xLong < xShort ? xLong : xShort) - 1e-7, hi = (xLong < xShort ? xShort : xLong) + 1e-7;
            // the first column whose x is at least lo, the last whose x is at most hi (x + 0.5 > 0: a cast floors it)
            int i0, i1;
            if (lo <= 0) i0 = 0;
            else if (lo > w - 0.5) i0 = lo > w ? w + 2 : w + 1;
            else {
                double t = lo + 0.5;
                int f = (int) t;
                i0 = f < t ? f + 1 : f;
                if (i0 < 1) i0 = 1;
            }
            if (hi >= w) i1 = w + 1;
            else if (hi < 0.5) i1 = hi < 0 ? -1 : 0;
            else i1 = (int) (hi + 0.5);
            if (exactEnds) {
                // past 2^20 nodes a side the spacing of nodes from an edge no longer clears the rounding: test the ends
                double rab = dxab * (y - ay), rbc = dxbc * (y - by), rca = dxca * (y - cy);
                while (i0 <= i1) {
                    double x = i0 == 0 ? 0 : i0 == w + 1 ? w : i0 - 0.5;
                    if (rab - dyab * (x - ax) >= 0 && rbc - dybc * (x - bx) >= 0 && rca - dyca * (x - cx) >= 0) break;
                    i0++;
                }
                while (i1 > i0) {
                    double x = i1 == 0 ? 0 : i1 == w + 1 ? w : i1 - 0.5;
                    if (rab - dyab * (x - ax) >= 0 && rbc - dybc * (x - bx) >= 0 && rca - dyca * (x - cx) >= 0) break;
                    i1--;
                }
            }
            if (i0 > i1) continue;
            // a corner on this row is an end of the span: cut it off
            if (y == ay || y == by || y == cy) {
                double xf = i0 == 0 ? 0 : i0 == w + 1 ? w : i0 - 0.5;
                if ((xf == ax && y == ay) || (xf == bx && y == by) || (xf == cx && y == cy)) i0++;
                if (i1 >= i0) {
                    double xl = i1 == 0 ? 0 : i1 == w + 1 ? w : i1 - 0.5;
                    if ((xl == ax && y == ay) || (xl == bx && y == by) || (xl == cx && y == cy)) i1--;
                }
            }
            if (i0 < iMin) i0 = iMin;
            if (i1 > iMax) i1 = iMax;
            if (i0 > i1) continue;
            int rowBase = (j == 0 ? h - 1 : j == h + 1 ? 0 : h - j) * w - 1;
            double p = az + gy * (y - ay) - gx * ax;
            int rowNode = j * cols;
            if (i0 == 0) {
                double e = Math.abs(heights[rowBase + 1] - p);
                if (e == e && Double.doubleToRawLongBits(e) > bestBits) {
                    bestBits = Double.doubleToRawLongBits(e);
                    found = rowNode;
                }
                i0 = 1;
            }
            int last = i1 <= w ? i1 : w;
            double x = i0 - 0.5;
            // the running maximum without a branch: a mask from the bits' difference takes the node or keeps the old one (a
            // mesh's small triangles change their best about every other node, each change a mispredicted branch); NaN, whose
            // bits lie above infinity's, is never taken, as no comparison takes it
            for (int i = i0; i <= last; i++, x++) {
                long eBits = Double.doubleToRawLongBits(Math.abs(heights[rowBase + i] - (p + gx * x)));
                long take = ((bestBits - eBits) & (eBits - NAN_BITS)) >> 63;
                bestBits ^= (bestBits ^ eBits) & take;
                found ^= (found ^ (rowNode + i)) & (int) take;
            }
            if (i1 == w + 1) {
                double e = Math.abs(heights[rowBase + w] - (p + gx * w));
                if (e == e && Double.doubleToRawLongBits(e) > bestBits) {
                    bestBits = Double.doubleToRawLongBits(e);
                    found = rowNode + w + 1;
                }
            }
        }
        node = found;
        error = found < 0 ? 0 : Double.longBitsToDouble(bestBits);
    }
}
