package org.treps.mesh;

import java.util.Arrays;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.IntStream;
import org.treps.model.HeightMap;
import org.treps.model.Progress;

/**
 * Greedy insertion on both cores: the canvas is cut along lines of nodes into a grid of tiles, the seams
 * (every tile side, the canvas edge included) are simplified first in one dimension, and each tile then
 * runs its own greedy insertion with its sides' seam vertices fixed. The tiles run in parallel; each is
 * deterministic and they are joined in tile order, so the mesh does not depend on thread timing (nor on
 * the number of cores: the grid depends on the map's size alone).
 *
 * <p>Why the bound still holds at every node: a node strictly inside a tile is measured by that tile's run,
 * which stops only when all of them are within the error. A node on a seam lies on the segment between two
 * consecutive seam vertices, and that segment is an edge of the mesh (a tile's hull edges are exactly its
 * sides' segments: collinear hull vertices are kept, and hull edges are never flipped), so the mesh there is
 * the segment's linear interpolation, which the 1-D pass keeps within the error. Neighbouring tiles share
 * each seam's vertices, so their hull edges coincide: no T-junctions.
 *
 * <p>Smaller tiles also keep each run's arrays in cache, which is worth as much as the second core on the
 * memory-bound sample (docs/performance.md, "Tiled greedy insertion").
 */
final class TiledTriangulation {
    /**
     * Tiles of about this many pixels a side: small enough that a tile's arrays stay in cache and its first,
     * tile-sized triangles are cheap to scan, large enough that the seams cost few triangles (measured on
     * the sample and the 4096² relief: 64 px gives -0.7 % and +1 % triangles against one run, 32 px +12 %
     * on the relief).
     */
    static final int TILE = 64;
    /** Maps narrower than this are not cut along that axis: they are fast anyway, and a flat one stays two triangles. */
    static final int CUT_FROM = 512;

    private final HeightNodes nodes;
    private final double maxError;
    /** Node columns and rows of the tile boundaries, first 0, last w + 1 (h + 1). */
    private final int[] xs, ys;
    /** Seam vertices strictly between two grid corners: vertical[k][l] on column xs[k] between rows ys[l], ys[l + 1]. */
    private final int[][][] vertical, horizontal;
    private double seamError;

    private TiledTriangulation(HeightNodes nodes, double maxError, int tilesX, int tilesY) {
        this.nodes = nodes;
        this.maxError = maxError;
        this.xs = cuts(nodes.w, tilesX);
        this.ys = cuts(nodes.h, tilesY);
        vertical = new int[xs.length][ys.length - 1][];
        horizontal = new int[ys.length][xs.length - 1][];
        for (int k = 0; k < xs.length; k++)
            for (int l = 0; l + 1 < ys.length; l++) vertical[k][l] = seam(true, xs[k], ys[l], ys[l + 1]);
        for (int l = 0; l < ys.length; l++)
            for (int k = 0; k + 1 < xs.length; k++) horizontal[l][k] = seam(false, ys[l], xs[k], xs[k + 1]);
    }

    /** The default grid for the map's size. */
    static TopSurface triangulate(HeightMap map, double maxError) {
        return triangulate(map, maxError, Progress.NONE);
    }

    /** As {@link #triangulate(HeightMap, double)}; {@code progress} hears tiles done of all. */
    static TopSurface triangulate(HeightMap map, double maxError, Progress progress) {
        return triangulate(map, maxError, tiles(map.width()), tiles(map.height()), progress);
    }

    static int tiles(int pixels) {
        return pixels < CUT_FROM ? 1 : pixels / TILE;
    }

    /** {@code tilesX} by {@code tilesY} tiles (fewer where the map is too small to cut that often). */
    static TopSurface triangulate(HeightMap map, double maxError, int tilesX, int tilesY) {
        return triangulate(map, maxError, tilesX, tilesY, Progress.NONE);
    }

    private static TopSurface triangulate(HeightMap map, double maxError, int tilesX, int tilesY, Progress progress) {
        TiledTriangulation t = new TiledTriangulation(new HeightNodes(map), maxError, tilesX, tilesY);
        int nx = t.xs.length - 1, n = nx * (t.ys.length - 1);
        AtomicLong done = new AtomicLong();
        TopSurface[] parts = IntStream.range(0, n).parallel().mapToObj(k -> {
            TopSurface part = t.tile(k % nx, k / nx);
            progress.update(done.incrementAndGet(), n);
            return part;
        }).toArray(TopSurface[]::new);
        return t.join(parts);
    }

    /** Boundaries along one axis of n pixels: nodes 0 and n + 1 (the canvas edge) and pixel-centre columns between. */
    private static int[] cuts(int n, int tiles) {
        tiles = Math.max(1, Math.min(tiles, n / 2));
        int[] c = new int[tiles + 1];
        for (int k = 1; k < tiles; k++) c[k] = (int) Math.round((double) k * (n + 1) / tiles);
        c[tiles] = n + 1;
        return c;
    }

    private TopSurface tile(int k, int l) {
        int[][] sides = {horizontal[l][k], vertical[k + 1][l], reversed(horizontal[l + 1][k]), reversed(vertical[k][l])};
        return new GreedyTriangulator(nodes, maxError, xs[k], ys[l], xs[k + 1], ys[l + 1], sides).run(Integer.MAX_VALUE).result();
    }

    /**
     * The nodes strictly between {@code from} and {@code to} along one line (column {@code fixed} when
     * vertical, else row {@code fixed}) that the segments' linear interpolation needs to stay within the
     * error: Douglas-Peucker, splitting at the farthest node (the first on a tie) until none is farther.
     */
    private int[] seam(boolean vertical, int fixed, int from, int to) {
        boolean[] keep = new boolean[to - from + 1];
        int[] stack = new int[2 * keep.length];
        int top = 0;
        stack[top++] = from;
        stack[top++] = to;
        double worst = 0;
        while (top > 0) {
            int b = stack[--top], a = stack[--top];
            double ta = coordinate(vertical, a), tb = coordinate(vertical, b);
            double za = height(vertical, fixed, a), zb = height(vertical, fixed, b);
            double best = -1;
            int found = -1;
            for (int p = a + 1; p < b; p++) {
                double e = Math.abs(height(vertical, fixed, p) - (za + (zb - za) * (coordinate(vertical, p) - ta) / (tb - ta)));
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
            keep[found - from] = true;
            stack[top++] = a;
            stack[top++] = found;
            stack[top++] = found;
            stack[top++] = b;
        }
        seamError = Math.max(seamError, worst);   // the seams are simplified in the constructor, on one thread
        int count = 0;
        for (boolean x : keep) if (x) count++;
        int[] out = new int[count];
        for (int p = from + 1, m = 0; p < to; p++) if (keep[p - from]) out[m++] = p;
        return out;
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

    /** One surface from the tiles' in tile order; a seam vertex (on a tile boundary) becomes one vertex shared by its tiles. */
    private TopSurface join(TopSurface[] parts) {
        int vertices = 0, corners = 0;
        double worst = seamError;
        for (TopSurface p : parts) {
            vertices += p.vertexCount();
            corners += p.triangles().length;
            worst = Math.max(worst, p.maxError());
        }
        // the joined vertex of each seam node met so far, + 1 (0: none yet): per seam column by row, per seam row by column
        int rows = nodes.rows(), cols = nodes.columns();
        int[] lineOfColumn = lines(xs, cols), lineOfRow = lines(ys, rows);
        int[] onColumn = new int[xs.length * rows], onRow = new int[ys.length * cols];
        double[] x = new double[vertices], y = new double[vertices];
        float[] z = new float[vertices];
        int[] tri = new int[corners];
        int n = 0, m = 0;
        for (TopSurface p : parts) {
            int[] local = new int[p.vertexCount()];
            for (int v = 0; v < local.length; v++) {
                int i = column(p.x()[v]), j = row(p.y()[v]);
                int slot = lineOfColumn[i] >= 0 ? lineOfColumn[i] * rows + j : lineOfRow[j] >= 0 ? lineOfRow[j] * cols + i : -1;
                int[] seen = lineOfColumn[i] >= 0 ? onColumn : onRow;
                if (slot >= 0 && seen[slot] > 0) {
                    local[v] = seen[slot] - 1;
                    continue;
                }
                if (slot >= 0) seen[slot] = n + 1;
                local[v] = n;
                x[n] = p.x()[v];
                y[n] = p.y()[v];
                z[n] = p.z()[v];
                n++;
            }
            for (int c : p.triangles()) tri[m++] = local[c];
        }
        return new TopSurface(nodes.w, nodes.h, Arrays.copyOf(x, n), Arrays.copyOf(y, n), Arrays.copyOf(z, n), tri, worst);
    }

    /** For each of n node columns (rows), its index among the tile boundaries {@code cuts}, or -1. */
    private static int[] lines(int[] cuts, int n) {
        int[] line = new int[n];
        Arrays.fill(line, -1);
        for (int k = 0; k < cuts.length; k++) line[cuts[k]] = k;
        return line;
    }

    private int column(double x) {
        return x == 0 ? 0 : x == nodes.w ? nodes.w + 1 : (int) (x + 0.5);
    }

    private int row(double y) {
        return y == 0 ? 0 : y == nodes.h ? nodes.h + 1 : (int) (y + 0.5);
    }
}
