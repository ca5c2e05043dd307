package org.treps.bench.painterly;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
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
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.treps.io.ImageFiles;
import org.treps.painterly.PainterlyRenderer;
import org.treps.painterly.PainterlyStyle;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;

/**
 * {@code treps paint} without the CLI: the bundled astronaut photo painted to a stroke folder, stroke
 * count fitted to the target (several painting runs), atlas pages and painting.png written.
 * Each call is seconds long, so each is timed once (single shot).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgs = {"-Xmx2g", "-Djava.awt.headless=true"})
@Warmup(iterations = 1)
@Measurement(iterations = 3)
public class PainterlyBench {
    /** "width:strokes": the demo sample's size, and the small test size. */
    @Param({"1024:5200", "320:400"})
    public String size;

    private Path dir;
    private RgbaImage photo;
    private int strokes;
    private int run;

    @Setup(Level.Trial) public void load() throws IOException {
        String[] parts = size.split(":");
        photo = PainterlyRenderer.resize(ImageFiles.read(Path.of("samples/photos/astronaut.jpg")), Integer.parseInt(parts[0]));
        strokes = Integer.parseInt(parts[1]);
        dir = Files.createTempDirectory("treps-bench-paint");
    }

    @TearDown(Level.Trial) public void delete() throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) Files.delete(p);
        }
    }

    @Benchmark public int paint() {
        PainterlyRenderer.Settings settings = new PainterlyRenderer.Settings(PainterlyStyle.IMPRESSIONIST, strokes, 1);
        return PainterlyRenderer.paint(photo, settings, dir.resolve("p" + run++), Progress.NONE).strokes();
    }
}
