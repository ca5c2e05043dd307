package org.treps.mesh;

import java.util.Arrays;
import org.treps.model.HeightMap;
import org.treps.model.Progress;

/**
 * Greedy insertion (Garland and Heckbert 1995, "Fast polygonal approximation of terrains and height
 * fields", the algorithm fogleman/hmm implements): start from the canvas's two corner triangles; each
 * triangle knows the node inside it (or on its edges) farthest from its plane; repeatedly insert the
 * worst node of all, split its triangle (or the two beside the edge it lies on), restore the Delaunay
 * property by edge flips, and measure only the triangles that changed. Stops once no node lies farther
 * than {@code maxError} from the mesh, or before the triangle count would pass {@code maxTriangles}.
 *
 * <p>Why the bound holds: every node of {@link HeightNodes} lies in (the closure of) some triangle, and
 * each triangle's error is the largest |z - plane| over all nodes it contains, found by visiting every
 * one of them. The run stops only when the largest error in the queue is at most maxError, so every node,
 * and with it every pixel centre, is within maxError of the surface. (A triangle at or below maxError is
 * never queued at all, which keeps the heap small; the result's maxError is the largest over all triangles.)
 * The queue pops equal errors in ascending slot order, so the run is reproducible bit for bit.
 *
 * <p>Triangles are stored counter-clockwise seen from +z, as half-edges: edge e of triangle e / 3 runs from vertex {@code tri[e]} to the next, and
 * {@code twin[e]} is the same edge in the neighbouring triangle (-1 on the canvas edge).
 *
 * <p>Without a cap the canvas is cut into tiles, merged into cells where smooth, run side by side ({@link TiledTriangulation}); one instance a
 * worker then triangulates one cell after another ({@link #cell}), each a node rectangle whose sides already carry their seam vertices and whose scan leaves
 * the sides' nodes to the seams' own bound. With a cap the whole canvas is one run, as the cap needs the
 * global greedy order.
 */
public final class GreedyTriangulator {
    private final HeightNodes nodes;
    /** Triangles at or below this error are never queued: the run stops before it would pop one of them. */
    private final double threshold;
    private PlaneScan scan;
    private double[] vx = new double[256], vy = new double[256];
    private float[] vz = new float[256];
    private int vertices;
    private int[] tri = new int[768], twin = new int[768];
    private int edges;
    private int[] candidate = new int[256];
    private double[] error = new double[256];
    private final TriangleQueue queue = new TriangleQueue();
    private int[] pending = new int[64];
    private int pendingCount;
    private boolean[] isPending = new boolean[256];
    /** For each vertex on the hull, the hull edge leaving it (read only while a cell's seam vertices go in). */
    private int[] hullFrom = new int[256];
    /** A twin argument of {@link #addTriangle} that a later call of the same step links; -1 means a hull edge. */
    private static final int LINKED_LATER = -2;

    /** One not yet started: {@link #cell} runs it on one cell after another, its arrays kept from each to the next. */
    GreedyTriangulator(HeightNodes nodes, double threshold) {
        this.nodes = nodes;
        this.threshold = threshold;
    }

    /**
     * Triangulates cell (i0, j0)..(i1, j1) with its {@code sides} ({@link #start}), reusing this instance's
     * arrays (a cell allocates only its result: the sample's 192 cells had allocated some 190 MB of arrays, which
     * the JVM must zero and the kernel map; docs/performance.md, "Meshes against a native peer").
     */
    TopSurface cell(int i0, int j0, int i1, int j1, int[][] sides) {
        vertices = 0;
        edges = 0;
        pendingCount = 0;
        queue.clear();
        start(i0, j0, i1, j1, sides);
        return run(Integer.MAX_VALUE).result();
    }

    /**
     * Starts on the node rectangle (i0, j0)..(i1, j1). With {@code sides} (the seam vertices strictly between the
     * corners, counter-clockwise: bottom by rising i, right by rising j, top by falling i, left by falling j)
     * those go in first, and only the nodes strictly inside are measured; without, every node is.
     */
    private void start(int i0, int j0, int i1, int j1, int[][] sides) {
        this.scan = sides == null ? new PlaneScan(nodes, 0, 0, nodes.columns() - 1, nodes.rows() - 1)
                : new PlaneScan(nodes, i0 + 1, j0 + 1, i1 - 1, j1 - 1);
        int a = addVertex(i0, j0), b = addVertex(i1, j0), c = addVertex(i1, j1), d = addVertex(i0, j1);
        int t0 = addTriangle(a, b, c, -1, -1, LINKED_LATER, -1);
        addTriangle(a, c, d, t0 + 2, -1, -1, -1);
        if (sides != null) {
            insertAlongHull(a, sides[0], j0, false);
            insertAlongHull(b, sides[1], i1, true);
            insertAlongHull(c, sides[2], j1, false);
            insertAlongHull(d, sides[3], i0, true);
        }
        flush();
    }

    /** Inserts the nodes {@code along} of one side, in the hull's direction from corner {@code from}: each lies on the hull edge leaving the last. */
    private void insertAlongHull(int from, int[] along, int fixed, boolean vertical) {
        int prev = from;
        for (int k : along) {
            int pn = vertical ? addVertex(fixed, k) : addVertex(k, fixed);
            splitEdge(pn, hullFrom[prev]);
            prev = pn;
        }
    }

    /** Runs until every measured node is within the threshold, or before the count would pass {@code maxTriangles}. */
    GreedyTriangulator run(int maxTriangles) {
        while (queue.size() > 0 && triangleOf(edges) + 2 <= maxTriangles) step();
        return this;
    }

    /**
     * The top surface of {@code map}: every pixel centre within {@code maxError} (in height units, 0..1)
     * of the mesh, unless the {@code maxTriangles} cap (at least 2) stopped it first. Without a cap
     * ({@code Integer.MAX_VALUE}) the canvas is triangulated in cells on all cores ({@link TiledTriangulation});
     * with one, as a single global run, since only the global greedy order says which triangles the cap keeps.
     */
    public static TopSurface triangulate(HeightMap map, double maxError, int maxTriangles) {
        return triangulate(map, maxError, maxTriangles, Progress.NONE);
    }

    /** As {@link #triangulate(HeightMap, double, int)}; {@code progress} hears cells done of all (the capped single run says nothing). */
    public static TopSurface triangulate(HeightMap map, double maxError, int maxTriangles, Progress progress) {
        if (!(maxError >= 0)) throw new IllegalArgumentException("maxError must be 0 or more, was " + maxError);
        if (maxTriangles < 2) throw new IllegalArgumentException("maxTriangles must be at least 2, was " + maxTriangles);
        if (maxTriangles == Integer.MAX_VALUE) return TiledTriangulation.triangulate(map, maxError, progress);
        return triangulateInOneRun(map, maxError, maxTriangles);
    }

    /**
     * The same bound as {@link #triangulate} but always one greedy run over the whole canvas, on one core:
     * what a cap needs, and the run a Delaunay library would have to replace (MeshLibraryBenchmark).
     * Vertices are numbered in insertion order, the four canvas corners first.
     */
    public static TopSurface triangulateInOneRun(HeightMap map, double maxError, int maxTriangles) {
        if (!(maxError >= 0)) throw new IllegalArgumentException("maxError must be 0 or more, was " + maxError);
        if (maxTriangles < 2) throw new IllegalArgumentException("maxTriangles must be at least 2, was " + maxTriangles);
        HeightNodes nodes = new HeightNodes(map);
        GreedyTriangulator whole = new GreedyTriangulator(nodes, maxError);
        whole.start(0, 0, nodes.columns() - 1, nodes.rows() - 1, null);
        return whole.run(maxTriangles).result();
    }

    TopSurface result() {
        double worst = 0;
        for (int t = 0, n = edges / 3; t < n; t++) worst = Math.max(worst, error[t]);
        return new TopSurface(nodes.w, nodes.h, Arrays.copyOf(vx, vertices), Arrays.copyOf(vy, vertices), Arrays.copyOf(vz, vertices),
                Arrays.copyOf(tri, edges), worst);
    }

    private void step() {
        int t = queue.top();   // stays queued: its slot is rewritten below and re-keyed in flush()
        int e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
        int p0 = tri[e0], p1 = tri[e1], p2 = tri[e2];
        int node = candidate[t];
        int cols = nodes.columns(), cj = node / cols, ci = node - cj * cols;
        int pn = addVertex(ci, cj);
        double px = vx[pn], py = vy[pn];
        if (orient(p0, p1, px, py) == 0) splitEdge(pn, e0);
        else if (orient(p1, p2, px, py) == 0) splitEdge(pn, e1);
        else if (orient(p2, p0, px, py) == 0) splitEdge(pn, e2);
        else {
            int h0 = twin[e0], h1 = twin[e1], h2 = twin[e2];
            int t0 = addTriangle(p0, p1, pn, h0, LINKED_LATER, LINKED_LATER, e0);
            int t1 = addTriangle(p1, p2, pn, h1, LINKED_LATER, t0 + 1, -1);
            int t2 = addTriangle(p2, p0, pn, h2, t0 + 2, t1 + 1, -1);
            legalize(t0);
            legalize(t1);
            legalize(t2);
        }
        flush();
    }

    /** Inserts vertex {@code pn}, which lies on edge {@code a}, splitting the triangle on each side of it. */
    private void splitEdge(int pn, int a) {
        int a0 = first(a), al = a0 + NEXT[a - a0], ar = a0 + PREV[a - a0];
        int p0 = tri[ar], pr = tri[a], pl = tri[al];
        int hal = twin[al], har = twin[ar];
        int b = twin[a];
        if (b < 0) {
            int t0 = addTriangle(pn, p0, pr, LINKED_LATER, har, -1, a0);
            int t1 = addTriangle(p0, pn, pl, t0, -1, hal, -1);
            legalize(t0 + 1);
            legalize(t1 + 2);
            return;
        }
        int b0 = first(b), bl = b0 + PREV[b - b0], br = b0 + NEXT[b - b0];
        int p1 = tri[bl];
        int hbl = twin[bl], hbr = twin[br];
        int t0 = addTriangle(p0, pr, pn, har, LINKED_LATER, LINKED_LATER, a0);
        int t1 = addTriangle(pr, p1, pn, hbr, LINKED_LATER, t0 + 1, b0);
        int t2 = addTriangle(p1, pl, pn, hbl, LINKED_LATER, t1 + 1, -1);
        int t3 = addTriangle(pl, p0, pn, hal, t0 + 2, t2 + 1, -1);
        legalize(t0);
        legalize(t1);
        legalize(t2);
        legalize(t3);
    }

    /** Flips edge {@code a} when the vertex across it lies inside its triangle's circumcircle, then the edges that exposes. */
    private void legalize(int a) {
        int b = twin[a];
        if (b < 0) return;
        int a0 = first(a), b0 = first(b);
        int al = a0 + NEXT[a - a0], ar = a0 + PREV[a - a0], bl = b0 + PREV[b - b0], br = b0 + NEXT[b - b0];
        int p0 = tri[ar], pr = tri[a], pl = tri[al], p1 = tri[bl];
        if (!inCircle(p0, pr, pl, p1)) return;
        // a flip must leave both triangles counter-clockwise; rounding in inCircle must not fold the mesh
        if (orient(p0, p1, vx[pl], vy[pl]) <= 0 || orient(p1, p0, vx[pr], vy[pr]) <= 0) return;
        int hal = twin[al], har = twin[ar], hbl = twin[bl], hbr = twin[br];
        int t0 = addTriangle(p0, p1, pl, LINKED_LATER, hbl, hal, a0);
        int t1 = addTriangle(p1, p0, pr, t0, har, hbr, b0);
        legalize(t0 + 1);
        legalize(t1 + 2);
    }

    /** Within a triangle, the next and the previous half-edge's place, by the place of one (0, 1, 2). */
    private static final int[] NEXT = {1, 2, 0}, PREV = {2, 0, 1};

    /**
     * The triangle of half-edge e, e / 3, the division done by a multiplication (exact for every int e of 0 or more):
     * C1, which runs `treps mesh`, divides by a constant with a division instruction, five of them in each legalize.
     */
    static int triangleOf(int e) {
        return (int) ((e * 0xAAAAAAABL) >>> 33);
    }

    /** The first half-edge of edge e's triangle. */
    private static int first(int e) {
        return 3 * triangleOf(e);
    }

    private double orient(int a, int b, double px, double py) {
        return (vx[b] - vx[a]) * (py - vy[a]) - (vy[b] - vy[a]) * (px - vx[a]);
    }

    /** Whether {@code d} lies strictly inside the circumcircle of the counter-clockwise triangle a, b, c. */
    private boolean inCircle(int a, int b, int c, int d) {
        double ax = vx[a] - vx[d], ay = vy[a] - vy[d];
        double bx = vx[b] - vx[d], by = vy[b] - vy[d];
        double cx = vx[c] - vx[d], cy = vy[c] - vy[d];
        double det = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
                + (cx * cx + cy * cy) * (ax * by - bx * ay);
        return det > 0;
    }

    private int addVertex(int i, int j) {
        if (vertices == vx.length) {
            int n = vertices * 2;
            vx = Arrays.copyOf(vx, n);
            vy = Arrays.copyOf(vy, n);
            vz = Arrays.copyOf(vz, n);
            hullFrom = Arrays.copyOf(hullFrom, n);
        }
        vx[vertices] = nodes.x(i);
        vy[vertices] = nodes.y(j);
        vz[vertices] = nodes.z(i, j);
        return vertices++;
    }

    /** Writes triangle (a, b, c) into the slot of half-edge {@code e} (a new one when -1), links its twins, marks it for measuring. */
    private int addTriangle(int a, int b, int c, int ab, int bc, int ca, int e) {
        if (e < 0) {
            e = edges;
            edges += 3;
            if (edges > tri.length) {
                tri = Arrays.copyOf(tri, tri.length * 2);
                twin = Arrays.copyOf(twin, twin.length * 2);
            }
            int t = triangleOf(e);
            if (t >= candidate.length) {
                candidate = Arrays.copyOf(candidate, candidate.length * 2);
                error = Arrays.copyOf(error, error.length * 2);
                isPending = Arrays.copyOf(isPending, isPending.length * 2);
            }
        }
        tri[e] = a;
        tri[e + 1] = b;
        tri[e + 2] = c;
        twin[e] = ab;
        twin[e + 1] = bc;
        twin[e + 2] = ca;
        if (ab >= 0) twin[ab] = e;
        else if (ab == -1) hullFrom[a] = e;
        if (bc >= 0) twin[bc] = e + 1;
        else if (bc == -1) hullFrom[b] = e + 1;
        if (ca >= 0) twin[ca] = e + 2;
        else if (ca == -1) hullFrom[c] = e + 2;
        int t = triangleOf(e);
        if (!isPending[t]) {
            isPending[t] = true;
            if (pendingCount == pending.length) pending = Arrays.copyOf(pending, pendingCount * 2);
            pending[pendingCount++] = t;
        }
        return e;
    }

    private void flush() {
        for (int k = 0; k < pendingCount; k++) {
            int t = pending[k];
            isPending[t] = false;
            measure(t);
            if (error[t] > threshold) queue.put(t, error[t]);
            else queue.remove(t);
        }
        pendingCount = 0;
    }

    /** Finds the node in triangle {@code t} farthest from its plane ({@link PlaneScan}). */
    private void measure(int t) {
        int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
        scan.measure(vx[a], vy[a], vz[a], vx[b], vy[b], vz[b], vx[c], vy[c], vz[c]);
        candidate[t] = scan.node;
        error[t] = scan.error;
    }
}
