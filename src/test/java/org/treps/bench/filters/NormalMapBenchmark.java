package org.treps.bench.filters;

import java.util.concurrent.TimeUnit;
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
import org.treps.filters.Edges;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.NormalMapFilter.Method;
import org.treps.model.YAxis;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/** The NormalMap texture filter on an 8192x8192 height field (256 MiB in, 768 MiB out). */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx4g")
@Warmup(iterations = 2)
@Measurement(iterations = 3)
public class NormalMapBenchmark {
    @Param({"FOUR_CROSS", "SOBEL"}) public Method method;

    private HeightMap height;
    private NormalMapFilter filter;

    @Setup public void setUp() {
        int n = 8192;
        float[] h = new float[n * n];
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) h[y * n + x] = (float) (0.5 + 0.25 * Math.sin(x * 0.013) * Math.cos(y * 0.021));
        height = new HeightMap(n, n, h);
        filter = new NormalMapFilter(method, 8, Edges.CLAMP, YAxis.UP);
    }

    @Benchmark public NormalMap normals() {
        return filter.normals(height);
    }
}
