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
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.filters.FilterChain;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;

/**
 * The seed's performance table: each preset on a 5,000-stroke 1024x768 painting (strokes up to 48 px,
 * in memory), at 1 thread and at one per core.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
public class SurfaceBenchmark {
    @Param({"standard", "complex", "fast", "simple"}) public String chain;
    @Param({"1", "2"}) public int threads;

    private Painting painting;
    private FilterChain filterChain;
    private BuildOptions options;

    @Setup public void setUp() {
        painting = SyntheticPaintings.generate(1024, 768, 5000, 48, 2010);
        painting.colour();
        filterChain = ChainPresets.load(chain);
        options = BuildOptions.defaults().withThreads(threads);
    }

    @Benchmark public Surface build() {
        return SurfaceBuilder.build(painting, filterChain, options);
    }
}
