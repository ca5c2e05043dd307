package org.treps.bench.mesh;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.triangulate.DelaunayTriangulationBuilder;
import org.locationtech.jts.triangulate.IncrementalDelaunayTriangulator;
import org.locationtech.jts.triangulate.quadedge.QuadEdgeSubdivision;
import org.locationtech.jts.triangulate.quadedge.Vertex;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.treps.mesh.GreedyTriangulator;
import org.treps.mesh.TopSurface;
import org.treps.model.HeightMap;

/**
 * Our greedy insertion against the Delaunay triangulation of JTS (org.locationtech.jts 1.20, test scope only), on
 * the very points one global greedy run keeps (the maps of {@link MeshBenchmark} at the default error, 0.005). JTS is
 * timed doing only part of the job: it triangulates a known point set, while {@code greedy} also chooses the
 * points and measures every triangle over every pixel. {@code jtsBatch} is the builder (sorted sites, the fastest
 * JTS offers); {@code jtsIncremental} inserts the points one by one in the greedy order, which is what a greedy
 * loop on top of JTS would have to do, before re-measuring anything. Run:
 * {@code mvn -Pbench test-compile exec:exec -Dbench.args="MeshLibraryBenchmark"}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx6g")
@Warmup(iterations = 2)
@Measurement(iterations = 3)
public class MeshLibraryBenchmark {
    @Param({"sample", "relief4096"}) public String map;

    private static final double ERROR = 0.005;
    /** JTS's snapping distance: the points are half a pixel apart at least, so any value below that changes nothing. */
    private static final double TOLERANCE = 1e-6;
    private HeightMap height;
    private List<Coordinate> sites;
    private Envelope canvas;

    @Setup public void setUp() {
        height = MeshBenchmark.heightMap(map);
        TopSurface s = GreedyTriangulator.triangulateInOneRun(height, ERROR, Integer.MAX_VALUE);
        sites = new ArrayList<>(s.vertexCount());
        // vertices are numbered in insertion order: the four canvas corners, then the greedy picks
        for (int i = 0; i < s.vertexCount(); i++) sites.add(new Coordinate(s.x()[i], s.y()[i], s.z()[i]));
        canvas = new Envelope(0, height.width(), 0, height.height());
    }

    /** One greedy run over the whole canvas: the run JTS would replace. */
    @Benchmark public TopSurface greedy() {
        return GreedyTriangulator.triangulateInOneRun(height, ERROR, Integer.MAX_VALUE);
    }

    /** What {@code treps mesh} does without a cap: tiles on all cores ({@link MeshBenchmark} times it at every error). */
    @Benchmark public TopSurface greedyTiled() {
        return GreedyTriangulator.triangulate(height, ERROR, Integer.MAX_VALUE);
    }

    @Benchmark public QuadEdgeSubdivision jtsBatch() {
        DelaunayTriangulationBuilder b = new DelaunayTriangulationBuilder();
        b.setSites(sites);
        b.setTolerance(TOLERANCE);
        return b.getSubdivision();
    }

    /** One shot, no warm-up: on the sample it takes minutes (its walks cross the canvas at every insertion). */
    @Benchmark @Warmup(iterations = 0) @Measurement(iterations = 1)
    public QuadEdgeSubdivision jtsIncremental() {
        QuadEdgeSubdivision sub = new QuadEdgeSubdivision(canvas, TOLERANCE);
        IncrementalDelaunayTriangulator t = new IncrementalDelaunayTriangulator(sub);
        for (Coordinate c : sites) t.insertSite(new Vertex(c.x, c.y, c.getZ()));
        return sub;
    }
}
