package org.treps.bench.rti;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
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
import org.treps.compose.colour.Srgb;
import org.treps.compose.colour.SrgbLevelTable;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.render.Light;
import org.treps.rti.DiffuseImages;
import org.treps.rti.LightDome;

/**
 * {@code treps rti}'s 48 dome images of the 1024x768 sample, row by row on one thread as the fit asks for them, lit
 * as stored and in linear light (a capture's default); and the 8-bit sRGB encode by Srgb.level's pow and by its
 * table (docs/performance.md, "RTI export in linear light").
 * {@code mvn -o -Pbench test-compile exec:exec -Dbench.args="DiffuseImagesBenchmark"}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 4, time = 2)
public class DiffuseImagesBenchmark {
    @State(Scope.Benchmark)
    public static class Dome {
        @Param({"false", "true"}) public boolean linearLight;

        DiffuseImages images;
        final List<Light> lights = LightDome.lights(48);
        int[] row;

        @Setup public void build() throws IOException {
            Painting painting = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
            images = new DiffuseImages(painting.colour(),
                    SurfaceBuilder.build(painting, ChainPresets.load("standard"), BuildOptions.defaults()).normalMap(), linearLight);
            row = new int[images.width()];
        }
    }

    @State(Scope.Benchmark)
    public static class Values {
        @Param({"pow", "table"}) public String encode;

        /** a dome image's worth of linear values, n·l times a linear level, seeded */
        final double[] values = new double[1024 * 768];

        @Setup public void draw() {
            SplittableRandom random = new SplittableRandom(13);
            for (int i = 0; i < values.length; i++) values[i] = random.nextDouble() * Srgb.linear(random.nextInt(256));
        }
    }

    @Benchmark public long domeImages(Dome d) {
        long sum = 0;
        for (Light l : d.lights)
            for (int y = 0; y < d.images.height(); y++) {
                d.images.row(l, y, d.row);
                sum += d.row[y % d.row.length];
            }
        return sum;
    }

    /** pow: Srgb.level; table: SrgbLevelTable.level, what DiffuseImages uses */
    @Benchmark public long encodeOneImage(Values v) {
        long sum = 0;
        if (v.encode.equals("table")) for (double x : v.values) sum += SrgbLevelTable.level(x);
        else for (double x : v.values) sum += Srgb.level(x);
        return sum;
    }
}
