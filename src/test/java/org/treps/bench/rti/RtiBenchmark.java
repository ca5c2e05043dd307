package org.treps.bench.rti;

import java.io.IOException;
import java.nio.file.Files;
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
import org.treps.compose.SurfaceBuilder;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.rti.RtiBasis;
import org.treps.rti.RtiExport;

/**
 * {@code treps rti}'s work after the build: 48 diffuse images of the 1024x768 sample, the per-pixel fit, the
 * writing and the held-out PSNR report, for each export (docs/performance.md, "RTI export"). Run from the project
 * folder: {@code mvn -Pbench test-compile exec:exec -Dbench.args=RtiBenchmark}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 4, time = 2)
public class RtiBenchmark {
    @Param({"ptm/ptm", "relight/ptm", "relight/hsh"}) public String export;

    private Painting painting;
    private NormalMap normals;
    private Path out;

    @Setup public void build() throws IOException {
        painting = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
        normals = SurfaceBuilder.build(painting, ChainPresets.load("standard"), BuildOptions.defaults()).normalMap();
        out = Files.createTempDirectory("treps-rti-bench");
    }

    @Benchmark public RtiExport.Report export() {
        String[] f = export.split("/");
        return RtiExport.run(painting.colour(), normals, RtiExport.Format.parse(f[0]), RtiBasis.parse(f[1]), 48, out, "sample");
    }
}
