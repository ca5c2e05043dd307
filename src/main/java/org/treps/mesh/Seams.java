package org.treps.mesh;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The fixed vertices along every cell side, the canvas edge included. A side is cut at every corner of a
 * cell that lies on it (a larger cell's side meets the corners of its smaller neighbours), and each piece
 * between two such corners is simplified on its own in one dimension. Both cells beside a piece see the
 * same corners and the same piece, so they insert the same vertices there and their hull edges coincide:
 * no T-junctions, whatever the cells' sizes.
 */
final class Seams {
    private final HeightNodes nodes;
    private final double maxError;
    private final int[] xs, ys;
    /** corner[k][l]: node (xs[k], ys[l]) is a corner of some cell. */
    private final boolean[][] corner;
    private final Map<Long, int[]> pieces = new HashMap<>();
    private double worst;

    /** Computes every cell's sides at once, on the calling thread. */
    Seams(HeightNodes nodes, double maxError, int[] xs, int[] ys, List<CellLayout.Cell> cells) {
        this.nodes = nodes;
        this.maxError = maxError;
        this.xs = xs;
        this.ys = ys;
        corner = new boolean[xs.length][ys.length];
        for (CellLayout.Cell c : cells) {
            corner[c.k0()][c.l0()] = true;
            corner[c.k1()][c.l0()] = true;
            corner[c.k0()][c.l1()] = true;
            corner[c.k1()][c.l1()] = true;
        }
    }

    /**
     * The vertices strictly between the corners of {@code c}'s sides, counter-clockwise: bottom by rising
     * column, right by rising row, top by falling column, left by falling row (what {@link GreedyTriangulator}'s
     * tile constructor takes).
     */
    int[][] sides(CellLayout.Cell c) {
        return new int[][] {along(false, c.l0(), c.k0(), c.k1()), along(true, c.k1(), c.l0(), c.l1()),
                reversed(along(false, c.l1(), c.k0(), c.k1())), reversed(along(true, c.k0(), c.l0(), c.l1()))};
    }

    /** The largest distance of a side's node from its pieces' interpolation, over all sides asked for so far. */
    double maxError() { return worst; }

    /** The vertices of line {@code line} (a column of xs when vertical, a row of ys) strictly between boundaries {@code from} and {@code to}, rising. */
    private int[] along(boolean vertical, int line, int from, int to) {
        int[] bounds = vertical ? ys : xs;
        int fixed = vertical ? xs[line] : ys[line];
        IntList out = new IntList();
        int start = from;
        for (int m = from + 1; m <= to; m++) {
            if (!(vertical ? corner[line][m] : corner[m][line])) continue;
            out.addAll(piece(vertical, fixed, bounds[start], bounds[m]));
            if (m < to) out.add(bounds[m]);
            start = m;
        }
        return out.toArray();
    }

    private int[] piece(boolean vertical, int fixed, int from, int to) {
        long key = ((long) (vertical ? 1 : 0) << 62) | ((long) fixed << 40) | ((long) from << 20) | to;
        return pieces.computeIfAbsent(key, k -> simplify(vertical, fixed, from, to));
    }

    /**
     * The nodes strictly between {@code from} and {@code to} along one line (column {@code fixed} when
     * vertical, else row {@code fixed}) that the segments' linear interpolation needs to stay within the
     * error: Douglas-Peucker, splitting at the farthest node (the first on a tie) until none is farther.
     */
    private int[] simplify(boolean vertical, int fixed, int from, int to) {
        int n = to - from + 1;
        // the line's coordinates and heights read once: the splits below visit each node about once a level
        double[] t = new double[n], z = new double[n];
        for (int p = from; p <= to; p++) {
            t[p - from] = coordinate(vertical, p);
            z[p - from] = height(vertical, fixed, p);
        }
        boolean[] keep = new boolean[n];
        int[] stack = new int[2 * n];
        int top = 0;
        stack[top++] = 0;
        stack[top++] = n - 1;
        while (top > 0) {
            int b = stack[--top], a = stack[--top];
            double ta = t[a], tb = t[b], za = z[a], zb = z[b];
            double best = -1;
            int found = -1;
            for (int p = a + 1; p < b; p++) {
                double e = Math.abs(z[p] - (za + (zb - za) * (t[p] - ta) / (tb - ta)));
                if (e > best) {
                    best = e;
                    found = p;
                }
            }
            if (found < 0) continue;
            if (best <= maxError) {
                worst = Math.max(worst, best);
                continue;
            }
            keep[found] = true;
            stack[top++] = a;
            stack[top++] = found;
            stack[top++] = found;
            stack[top++] = b;
        }
        IntList out = new IntList();
        for (int p = 1; p < n - 1; p++) if (keep[p]) out.add(from + p);
        return out.toArray();
    }

    private double coordinate(boolean vertical, int p) {
        return vertical ? nodes.y(p) : nodes.x(p);
    }

    private double height(boolean vertical, int fixed, int p) {
        return vertical ? nodes.z(fixed, p) : nodes.z(p, fixed);
    }

    private static int[] reversed(int[] a) {
        int[] r = new int[a.length];
        for (int i = 0; i < a.length; i++) r[i] = a[a.length - 1 - i];
        return r;
    }

    /** A growable list of ints, enough for a side's vertices. */
    private static final class IntList {
        private int[] a = new int[8];
        private int n;

        void add(int v) {
            if (n == a.length) a = java.util.Arrays.copyOf(a, 2 * n);
            a[n++] = v;
        }

        void addAll(int[] vs) {
            for (int v : vs) add(v);
        }

        int[] toArray() { return java.util.Arrays.copyOf(a, n); }
    }
}
