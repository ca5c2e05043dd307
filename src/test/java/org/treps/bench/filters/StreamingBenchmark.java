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
 * Standard on a 4096x4096 painting with up to a million generated strokes, in a JVM capped at 512 MB:
 * strokes are generated as the cursor asks for them, so only the canvas and the in-flight stamps are
 * held. One shot per size, to show time growing linearly with the stroke count.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx512m")
@Warmup(iterations = 1)
@Measurement(iterations = 1)
public class StreamingBenchmark {
    @Param({"250000", "500000", "1000000"}) public int strokes;

    private Painting painting;
    private FilterChain chain;

    @Setup public void setUp() {
        painting = SyntheticPaintings.generate(4096, 4096, strokes, 32, 7);
        chain = ChainPresets.load("standard");
    }

    @Benchmark public Surface build() {
        return SurfaceBuilder.build(painting, chain, BuildOptions.defaults());
    }
}
