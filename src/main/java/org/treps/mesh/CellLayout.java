package org.treps.mesh;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;

/**
 * Which rectangles of the tile grid are triangulated as one cell: a quadtree over the tiles, merged bottom up
 * wherever a 2x2 group (or the 2x1, 1x2, 1x1 group at the grid's edge) is expected to need at most
 * {@code budget} triangles in all. Rough paint keeps its 64 px tiles; smooth relief and flat paint merge into
 * cells sized by their content, so they no longer pay the tiles' minimum of two triangles each plus the seams'
 * points (a blank canvas is one cell, two triangles, at any size).
 *
 * <p>The expectation comes from one scan of each tile: its largest distance e from the two triangles over its
 * corners. For a smooth surface the interpolation error over a triangle grows with its area, so a tile within
 * e needs about 2 e / E triangles to come within E, and a group needs the sum of its tiles'. It is an estimate,
 * used only for the layout: the bound itself is kept by each cell's greedy run and the seams, as before, and
 * the layout depends on the map alone (not on threads), so the mesh stays the same on every run.
 */
final class CellLayout {
    /** Tiles k0..k1 - 1 across and l0..l1 - 1 up: nodes xs[k0]..xs[k1] by ys[l0]..ys[l1]. */
    record Cell(int k0, int l0, int k1, int l1) {}

    private CellLayout() {}

    /**
     * The cells over the tiles between node columns {@code xs} and rows {@code ys}, in quadtree order
     * (Z-order of the groups, which is also the order the tiles' parts are joined in).
     */
    static List<Cell> of(HeightNodes nodes, int[] xs, int[] ys, double maxError, double budget) {
        int nx = xs.length - 1, ny = ys.length - 1;
        // a tile whose estimate alone passes the budget can never merge: its scan may stop there
        double stopAt = maxError * budget / 2;
        double[] estimate = IntStream.range(0, nx * ny).parallel()
                .mapToDouble(t -> expectedTriangles(fitError(nodes, xs[t % nx], ys[t / nx], xs[t % nx + 1], ys[t / nx + 1], stopAt), maxError))
                .toArray();
        int levels = 0;
        while ((1 << levels) < Math.max(nx, ny)) levels++;
        // whole[L][p + q * width(L)]: the group at level L is one cell; sum[L][..] its expected triangles
        boolean[][] whole = new boolean[levels + 1][];
        double[][] sum = new double[levels + 1][];
        whole[0] = new boolean[nx * ny];
        java.util.Arrays.fill(whole[0], true);
        sum[0] = estimate;
        for (int level = 1; level <= levels; level++) {
            int w = groups(nx, level), h = groups(ny, level), cw = groups(nx, level - 1), ch = groups(ny, level - 1);
            whole[level] = new boolean[w * h];
            sum[level] = new double[w * h];
            for (int q = 0; q < h; q++)
                for (int p = 0; p < w; p++) {
                    boolean all = true;
                    double s = 0;
                    for (int dq = 0; dq < 2; dq++)
                        for (int dp = 0; dp < 2; dp++) {
                            int cp = 2 * p + dp, cq = 2 * q + dq;
                            if (cp >= cw || cq >= ch) continue;
                            all &= whole[level - 1][cp + cq * cw];
                            s += sum[level - 1][cp + cq * cw];
                        }
                    whole[level][p + q * w] = all && s <= budget;
                    sum[level][p + q * w] = s;
                }
        }
        List<Cell> cells = new ArrayList<>();
        emit(whole, levels, 0, 0, nx, ny, cells);
        return cells;
    }

    /** Groups of 2^level tiles along an axis of n tiles. */
    private static int groups(int n, int level) {
        return (n + (1 << level) - 1) >> level;
    }

    private static void emit(boolean[][] whole, int level, int p, int q, int nx, int ny, List<Cell> cells) {
        int size = 1 << level, k0 = p * size, l0 = q * size;
        if (k0 >= nx || l0 >= ny) return;
        if (whole[level][p + q * groups(nx, level)]) {
            cells.add(new Cell(k0, l0, Math.min(k0 + size, nx), Math.min(l0 + size, ny)));
            return;
        }
        for (int dq = 0; dq < 2; dq++)
            for (int dp = 0; dp < 2; dp++) emit(whole, level - 1, 2 * p + dp, 2 * q + dq, nx, ny, cells);
    }

    /** About how many triangles a tile whose two corner triangles miss its nodes by {@code fitError} needs to come within maxError. */
    static double expectedTriangles(double fitError, double maxError) {
        if (fitError == 0) return 0;
        return maxError == 0 ? Double.POSITIVE_INFINITY : 2 * fitError / maxError;
    }

    /**
     * The largest |z - fit| over the nodes of the closed rectangle (i0, j0)..(i1, j1), the fit being the two
     * triangles split along the diagonal from (i0, j0) to (i1, j1) that a cell's greedy run starts from; the
     * scan stops early once it passes {@code stopAt}.
     */
    static double fitError(HeightNodes nodes, int i0, int j0, int i1, int j1, double stopAt) {
        double x0 = nodes.x(i0), y0 = nodes.y(j0), dx = nodes.x(i1) - x0, dy = nodes.y(j1) - y0;
        double za = nodes.z(i0, j0), zb = nodes.z(i1, j0), zc = nodes.z(i1, j1), zd = nodes.z(i0, j1);
        float[] heights = nodes.heights();
        int w = nodes.w;
        double worst = 0;
        for (int j = j0; j <= j1; j++) {
            double v = (nodes.y(j) - y0) / dy;
            // along the row the fit is linear on each side of the diagonal (u = v): below it triangle a, b, c, above it a, c, d
            double lowAt0 = za + (zc - zb) * v, lowSlope = (zb - za) / dx, highAt0 = za + (zd - za) * v, highSlope = (zc - zd) / dx;
            double split = x0 + v * dx;
            int row = nodes.rowOffset(j) - 1;
            int first = Math.max(i0, 1), last = Math.min(i1, w);
            // the canvas-edge nodes (i = 0 or w + 1) take the nearest pixel's height, as HeightNodes.z does
            if (i0 == 0) worst = Math.max(worst, Math.abs(heights[row + 1] - (highAt0 + highSlope * -x0)));
            if (i1 == w + 1) worst = Math.max(worst, Math.abs(heights[row + w] - (lowAt0 + lowSlope * (w - x0))));
            // pixel-centre nodes: column i at x = i - 0.5, left of the diagonal on the upper triangle, from it on the lower
            // (comparisons, not Math.max, and a cast for the ceiling: C1, which runs `treps mesh`, calls both of those)
            double c = split + 0.5;
            int cut = (int) c;
            if (cut < c) cut++;
            cut = Math.min(last + 1, Math.max(first, cut));
            for (int i = first; i < cut; i++) {
                double e = Math.abs(heights[row + i] - (highAt0 + highSlope * (i - 0.5 - x0)));
                if (e > worst) worst = e;
            }
            for (int i = cut; i <= last; i++) {
                double e = Math.abs(heights[row + i] - (lowAt0 + lowSlope * (i - 0.5 - x0)));
                if (e > worst) worst = e;
            }
            if (worst > stopAt) return worst;
        }
        return worst;
    }
}
