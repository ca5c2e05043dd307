package org.treps.mesh;

/**
 * Finds, for one triangle at a time, the node inside it (closed, corners excluded) farthest from the
 * triangle's plane: the first in row order on a tie, the measure {@link GreedyTriangulator}'s bound rests on.
 *
 * <p>Why it is shaped like this: each row's span comes from the edges' slopes (no division per row) and is
 * then cut by exact orientation tests to the nodes inside (coordinates on the half-pixel grid make those
 * products exact), so the walk along a row tests nothing but the error. One branchy walk beat a vectorised
 * row maximum followed by a second walk (measured: the best changes rarely, so its branch is cheap, while a
 * running maximum's dependency chain stalls on every node).
 *
 * <p>Only the nodes of a given rectangle count: a cell leaves its sides to the seams' bound, so a rounding
 * of the plane there can never choose a seam node (which the neighbouring cell would not get).
 */
final class PlaneScan {
    private final HeightNodes nodes;
    private final float[] heights;
    private final int w;
    private double ax, ay, bx, by, cx, cy;
    private double az, gx, gy;
    private double x0, y0, y1, y2, x1, x2, longSlope, lowSlope, highSlope;
    private int spanFirst, spanLast;
    private final int iMin, jMin, iMax, jMax;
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
        this.nodes = nodes;
        this.iMin = iMin;
        this.jMin = jMin;
        this.iMax = iMax;
        this.jMax = jMax;
        this.heights = nodes.heights();
        this.w = nodes.w;
    }

    /** Measures the counter-clockwise triangle (a, b, c); the result is in {@link #node} and {@link #error}. */
    void measure(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz) {
        setTriangle(ax, ay, az, bx, by, bz, cx, cy, cz);
        double best = -1;
        int found = -1, cols = nodes.columns();
        for (int j = Math.max(jMin, nodes.firstRowAtOrAfter(y0)), jEnd = Math.min(jMax, nodes.lastRowAtOrBefore(y2)); j <= jEnd; j++) {
            if (!span(j)) continue;
            int rowBase = nodes.rowOffset(j) - 1;
            double p = planeAtX0(j), g = gx, y = nodes.y(j);
            if (spanFirst == 0) {
                double e = Math.abs(heights[rowBase + 1] - p);
                if (e > best && !isCorner(0, y)) {
                    best = e;
                    found = j * cols;
                }
            }
            for (int i = Math.max(spanFirst, 1), last = Math.min(spanLast, w); i <= last; i++) {
                double x = i - 0.5;
                double e = Math.abs(heights[rowBase + i] - (p + g * x));
                if (e > best && !isCorner(x, y)) {
                    best = e;
                    found = j * cols + i;
                }
            }
            if (spanLast == w + 1) {
                double e = Math.abs(heights[rowBase + w] - (p + g * w));
                if (e > best && !isCorner(w, y)) {
                    best = e;
                    found = j * cols + w + 1;
                }
            }
        }
        node = found;
        error = found < 0 ? 0 : best;
    }

    private void setTriangle(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz) {
        this.ax = ax;
        this.ay = ay;
        this.bx = bx;
        this.by = by;
        this.cx = cx;
        this.cy = cy;
        this.az = az;
        double ux = bx - ax, uy = by - ay, uz = bz - az;
        double vx = cx - ax, vy = cy - ay, vz = cz - az;
        double det = ux * vy - vx * uy;
        gx = (uz * vy - vz * uy) / det;
        gy = (ux * vz - vx * uz) / det;
        // the corners by y, lowest first; the long edge (lowest to highest) bounds one side of every row
        double px = ax, py = ay, qx = bx, qy = by, rx = cx, ry = cy, s;
        if (qy < py) { s = px; px = qx; qx = s; s = py; py = qy; qy = s; }
        if (ry < qy) { s = qx; qx = rx; rx = s; s = qy; qy = ry; ry = s; }
        if (qy < py) { s = px; px = qx; qx = s; s = py; py = qy; qy = s; }
        x0 = px;
        y0 = py;
        x1 = qx;
        y1 = qy;
        x2 = rx;
        y2 = ry;
        longSlope = (x2 - x0) / (y2 - y0);
        lowSlope = y1 > y0 ? (x1 - x0) / (y1 - y0) : 0;
        highSlope = y2 > y1 ? (x2 - x1) / (y2 - y1) : 0;
    }

    /** Sets spanFirst..spanLast to the columns of row j inside the triangle; false when there are none. */
    private boolean span(int j) {
        double y = nodes.y(j);
        double xLong = x0 + longSlope * (y - y0);
        double xShort = y < y1 ? x0 + lowSlope * (y - y0) : y2 == y1 ? x1 : x1 + highSlope * (y - y1);
        // a comparison, not Math.min/max(double): C1, which runs `treps mesh`, calls those (both ends are finite)
        double lo = xLong < xShort ? xLong : xShort, hi = xLong < xShort ? xShort : xLong;
        int i0 = nodes.firstColumnAtOrAfter(lo - 1e-7), i1 = nodes.lastColumnAtOrBefore(hi + 1e-7);
        // the rounded span may reach a node past an edge; a row meets a triangle in one interval, so trim its ends
        while (i0 <= i1 && !inside(nodes.x(i0), y)) i0++;
        while (i1 > i0 && !inside(nodes.x(i1), y)) i1--;
        spanFirst = Math.max(i0, iMin);
        spanLast = Math.min(i1, iMax);
        return spanFirst <= spanLast;
    }

    /** The plane at (0, y) of row j; + gx x along the row. */
    private double planeAtX0(int j) {
        return az + gy * (nodes.y(j) - ay) - gx * ax;
    }

    private boolean inside(double x, double y) {
        return orient(ax, ay, bx, by, x, y) >= 0 && orient(bx, by, cx, cy, x, y) >= 0 && orient(cx, cy, ax, ay, x, y) >= 0;
    }

    private static double orient(double px, double py, double qx, double qy, double x, double y) {
        return (qx - px) * (y - py) - (qy - py) * (x - px);
    }

    private boolean isCorner(double x, double y) {
        return (ax == x && ay == y) || (bx == x && by == y) || (cx == x && cy == y);
    }
}
