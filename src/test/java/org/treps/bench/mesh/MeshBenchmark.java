package org.treps.bench.mesh;

import java.nio.file.Path;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.treps.compose.SurfaceBuilder;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.mesh.GreedyTriangulator;
import org.treps.mesh.TopSurface;
import org.treps.model.HeightMap;

/**
 * Greedy-insertion triangulation of the top surface ({@code treps mesh}): the bundled 1024x768 sample's
 * standard-chain height map, a 4096x4096 map of seeded smooth relief (waves under a dome), and a 4096x4096
 * map of a few broad bumps ({@link SmoothBumps}, where fixed tiles cost the most), at several errors
 * (fractions of the relief depth). The triangle count is reported beside the time, to set
 * against a full grid's 2 w h. Run from the project folder:
 * {@code mvn -Pbench test-compile exec:exec -Dbench.args="MeshBenchmark -prof gc"}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx6g")
@Warmup(iterations = 2)
@Measurement(iterations = 3)
public class MeshBenchmark {
    @Param({"sample", "relief4096", "bumps4096"}) public String map;
    @Param({"0.02", "0.005", "0.001"}) public double error;

    private HeightMap height;

    @Setup public void setUp() { height = heightMap(map); }

    /** The map a {@code map} parameter names: "sample" (the bundled sample, Standard chain), "relief4096" or "bumps4096". */
    public static HeightMap heightMap(String map) {
        return switch (map) {
            case "sample" -> SurfaceBuilder.build(PaintingFiles.open(Path.of("samples/astronaut-strokes")), ChainPresets.load("standard")).heightMap();
            case "bumps4096" -> SmoothBumps.of(4096, 4096, 7);
            default -> relief(4096, 4096, 7);
        };
    }

    /** Twelve seeded waves of 40 to 800 px wavelength under a broad dome, scaled to 0..1: hills and valleys at several sizes. */
    static HeightMap relief(int w, int h, long seed) {
        Random rnd = new Random(seed);
        int waves = 12;
        double[] fx = new double[waves], fy = new double[waves], phase = new double[waves], amp = new double[waves];
        for (int k = 0; k < waves; k++) {
            double wavelength = 40 * Math.pow(20, rnd.nextDouble()), angle = rnd.nextDouble() * Math.PI;
            fx[k] = 2 * Math.PI / wavelength * Math.cos(angle);
            fy[k] = 2 * Math.PI / wavelength * Math.sin(angle);
            phase[k] = rnd.nextDouble() * 2 * Math.PI;
            amp[k] = wavelength / 800;
        }
        float[] d = new float[w * h];
        float lo = Float.MAX_VALUE, hi = -Float.MAX_VALUE;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double dx = (x - w / 2.0) / w, dy = (y - h / 2.0) / h, v = 2 * Math.max(0, 1 - 4 * (dx * dx + dy * dy));
                for (int k = 0; k < waves; k++) v += amp[k] * Math.sin(fx[k] * x + fy[k] * y + phase[k]);
                int i = y * w + x;
                d[i] = (float) v;
                lo = Math.min(lo, d[i]);
                hi = Math.max(hi, d[i]);
            }
        for (int i = 0; i < d.length; i++) d[i] = (d[i] - lo) / (hi - lo);
        return new HeightMap(w, h, d);
    }

    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.EVENTS)
    public static class Counts {
        public long triangles;
        public long gridTriangles;
        /** CPU time of the whole process during the call (all threads: the tiles run on every core), ms: steadier than wall time on a busy machine. */
        public long cpuMillis;

        @Setup(Level.Iteration) public void clear() {
            triangles = 0;
            gridTriangles = 0;
            cpuMillis = 0;
        }
    }

    private static final com.sun.management.OperatingSystemMXBean OS =
            (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();

    @Benchmark public TopSurface triangulate(Counts counts) {
        long cpu = OS.getProcessCpuTime();
        TopSurface s = GreedyTriangulator.triangulate(height, error, Integer.MAX_VALUE);
        counts.cpuMillis = (OS.getProcessCpuTime() - cpu) / 1_000_000;
        counts.triangles = s.triangleCount();
        counts.gridTriangles = 2L * height.width() * height.height();
        return s;
    }
}
