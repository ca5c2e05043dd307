package org.treps.mesh;

import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.IntStream;
import org.treps.model.HeightMap;
import org.treps.model.Progress;

/**
 * Greedy insertion on both cores: the canvas is cut along lines of nodes into a grid of tiles, tiles that are
 * expected to need few triangles together merge into larger cells ({@link CellLayout}, a quadtree over the
 * tiles), the cell sides (the canvas edge included) are simplified first in one dimension ({@link Seams}),
 * and each cell then runs its own greedy insertion with its sides' vertices fixed. The cells run in
 * parallel; each is deterministic and they are joined in cell order, so the mesh does not depend on thread
 * timing (nor on the number of cores: the tiles depend on the map's size alone, the cells on its heights).
 *
 * <p>Why the bound still holds at every node: a node strictly inside a cell is measured by that cell's run,
 * which stops only when all of them are within the error. A node on a side lies on the segment between two
 * consecutive side vertices, and that segment is an edge of the mesh (a cell's hull edges are exactly its
 * sides' segments: collinear hull vertices are kept, and hull edges are never flipped), so the mesh there is
 * the segment's linear interpolation, which the 1-D pass keeps within the error. Neighbouring cells share
 * each side piece's vertices, so their hull edges coincide: no T-junctions.
 *
 * <p>Smaller tiles also keep each run's arrays in cache, which is worth as much as the second core on the
 * memory-bound sample (docs/performance.md, "Tiled greedy insertion"); rough paint therefore keeps them,
 * while smooth relief merges them (docs/performance.md, "Cells sized by content").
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
    /**
     * Tiles merge into one cell while the cell is expected to need at most this many triangles
     * ({@link CellLayout}, an estimate that runs high on smooth relief). Measured on the 4096² smooth maps at
     * E = 0.02, 0.005 and 0.001 (docs/performance.md, "Cells sized by content"): 64 keeps every count within
     * 4 % of the global run's, most below it; 128 saves 1-4 % more but costs 14-24 % more CPU time (a merged
     * cell's first scans are cell-sized), and the whole `treps mesh` is held to a native peer's time; 16 cost
     * the bumps 17 % more triangles.
     */
    static final double CELL_TRIANGLES = 64;

    private final HeightNodes nodes;
    private final double maxError;
    /** Node columns and rows of the tile boundaries, first 0, last w + 1 (h + 1). */
    private final int[] xs, ys;
    private final List<CellLayout.Cell> cells;
    private final int[][][] sides;
    private final double seamError;

    private TiledTriangulation(HeightNodes nodes, double maxError, int tilesX, int tilesY, double cellTriangles) {
        this.nodes = nodes;
        this.maxError = maxError;
        this.xs = cuts(nodes.w, tilesX);
        this.ys = cuts(nodes.h, tilesY);
        this.cells = CellLayout.of(nodes, xs, ys, maxError, cellTriangles);
        Seams seams = new Seams(nodes, maxError, xs, ys, cells);
        sides = new int[cells.size()][][];
        for (int c = 0; c < sides.length; c++) sides[c] = seams.sides(cells.get(c));
        seamError = seams.maxError();
    }

    /** The default grid for the map's size. */
    static TopSurface triangulate(HeightMap map, double maxError) {
        return triangulate(map, maxError, Progress.NONE);
    }

    /** As {@link #triangulate(HeightMap, double)}; {@code progress} hears cells done of all. */
    static TopSurface triangulate(HeightMap map, double maxError, Progress progress) {
        return triangulate(map, maxError, tiles(map.width()), tiles(map.height()), CELL_TRIANGLES, progress);
    }

    static int tiles(int pixels) {
        return pixels < CUT_FROM ? 1 : pixels / TILE;
    }

    /** {@code tilesX} by {@code tilesY} tiles (fewer where the map is too small to cut that often), merged into cells as by default. */
    static TopSurface triangulate(HeightMap map, double maxError, int tilesX, int tilesY) {
        return triangulate(map, maxError, tilesX, tilesY, CELL_TRIANGLES, Progress.NONE);
    }

    /** As {@link #triangulate(HeightMap, double, int, int)}, tiles merging while a cell is expected to need at most {@code cellTriangles} (below 0: never, each tile its own cell). */
    static TopSurface triangulate(HeightMap map, double maxError, int tilesX, int tilesY, double cellTriangles) {
        return triangulate(map, maxError, tilesX, tilesY, cellTriangles, Progress.NONE);
    }

    private static TopSurface triangulate(HeightMap map, double maxError, int tilesX, int tilesY, double cellTriangles, Progress progress) {
        TiledTriangulation t = new TiledTriangulation(new HeightNodes(map), maxError, tilesX, tilesY, cellTriangles);
        int n = t.cells.size();
        // the largest cells first, so a big one does not start last on an idle core; joined in cell order all the same
        Integer[] order = new Integer[n];
        for (int c = 0; c < n; c++) order[c] = c;
        Arrays.sort(order, (a, b) -> Long.compare(t.area(b), t.area(a)));
        AtomicLong done = new AtomicLong();
        AtomicInteger next = new AtomicInteger();
        TopSurface[] parts = new TopSurface[n];
        // one triangulator a worker, taking the next cell as it finishes one, so its arrays serve every cell it runs
        int workers = Math.min(n, Runtime.getRuntime().availableProcessors());
        IntStream.range(0, workers).parallel().forEach(k -> {
            GreedyTriangulator worker = new GreedyTriangulator(t.nodes, t.maxError);
            for (int m; (m = next.getAndIncrement()) < n; ) {
                int c = order[m];
                parts[c] = t.cell(worker, c);
                progress.update(done.incrementAndGet(), n);
            }
        });
        return t.join(parts);
    }

    /** Boundaries along one axis of n pixels: nodes 0 and n + 1 (the canvas edge) and pixel-centre columns between. */
    static int[] cuts(int n, int tiles) {
        tiles = Math.max(1, Math.min(tiles, n / 2));
        int[] c = new int[tiles + 1];
        for (int k = 1; k < tiles; k++) c[k] = (int) Math.round((double) k * (n + 1) / tiles);
        c[tiles] = n + 1;
        return c;
    }

    private long area(int c) {
        CellLayout.Cell cell = cells.get(c);
        return (long) (xs[cell.k1()] - xs[cell.k0()]) * (ys[cell.l1()] - ys[cell.l0()]);
    }

    private TopSurface cell(GreedyTriangulator worker, int c) {
        CellLayout.Cell cell = cells.get(c);
        return worker.cell(xs[cell.k0()], ys[cell.l0()], xs[cell.k1()], ys[cell.l1()], sides[c]);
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
            double[] px = p.x(), py = p.y();
            float[] pz = p.z();
            for (int v = 0; v < local.length; v++) {
                int i = column(px[v]), j = row(py[v]);
                int slot = lineOfColumn[i] >= 0 ? lineOfColumn[i] * rows + j : lineOfRow[j] >= 0 ? lineOfRow[j] * cols + i : -1;
                int[] seen = lineOfColumn[i] >= 0 ? onColumn : onRow;
                if (slot >= 0 && seen[slot] > 0) {
                    local[v] = seen[slot] - 1;
                    continue;
                }
                if (slot >= 0) seen[slot] = n + 1;
                local[v] = n;
                x[n] = px[v];
                y[n] = py[v];
                z[n] = pz[v];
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
