package org.treps.bench.compose;

import java.nio.file.Path;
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
import org.treps.bench.filters.SampleBenchmark;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;

/**
 * What composited colour adds to a build (docs/performance.md, "Colour compositing"): {@code SurfaceBuilder.build} of
 * samples/astronaut-strokes (1024x768, 5,200 strokes, read into memory beforehand) with the Standard chain and the
 * default threads, with no colour, {@code alpha} and {@code km} over white. Run from the project folder:
 * {@code mvn -Pbench test-compile exec:exec -Dbench.args="ColourBenchmark"}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class ColourBenchmark {
    @Param({"none", "alpha", "km"}) public String colour;

    private Painting painting;
    private FilterChain chain;
    private BuildOptions options;

    @Setup public void setUp() {
        painting = SampleBenchmark.inMemory(PaintingFiles.open(Path.of("samples", "astronaut-strokes")));
        chain = ChainPresets.load("standard");
        options = colour.equals("none") ? BuildOptions.defaults()
                : BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.parse(colour), ColourCanvas.WHITE));
    }

    @Benchmark public Surface build() {
        return SurfaceBuilder.build(painting, chain, options);
    }
}
