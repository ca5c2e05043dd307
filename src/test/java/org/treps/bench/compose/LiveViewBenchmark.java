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
import org.treps.compose.BuildOptions;
import org.treps.compose.LiveNormals;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.render.reference.LivePreview;

/**
 * The main sample built with the Standard chain, with no live view and with the GUI's lit live view
 * (partial canvases every 300 strokes into LiveNormals, each frame lit by LivePreview at 320 px, as
 * BuildWorker does less the AWT scaling), one thread per core. Issue 14 allows the live view 20 %.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 2)
@Measurement(iterations = 8)
public class LiveViewBenchmark {
    @Param({"off", "lit"}) public String live;

    private Painting painting;
    private FilterChain chain;

    @Setup public void setUp() {
        painting = PaintingFiles.open(Path.of("samples/astronaut-strokes"));
        painting.colour();
        chain = ChainPresets.load("standard");
    }

    @Benchmark public Surface build() {
        if (live.equals("off")) return SurfaceBuilder.build(painting, chain, BuildOptions.defaults());
        LivePreview preview = new LivePreview(painting.colour(), 320);
        try (LiveNormals lit = new LiveNormals(chain, f -> preview.light(f.normals()))) {
            return SurfaceBuilder.build(painting, chain, BuildOptions.defaults().withLiveView(lit, 300));
        }
    }
}
