package org.treps.bench.io;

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
import org.treps.io.GeneratedStrokePainting;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Reading a generated stroke painting: the validating pass alone ({@code open}), streaming every
 * stroke ({@code strokes}), and streaming every stroke with its pixels ({@code strokesWithImages}).
 * Heap capped at 256 MB as in the streaming test.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgs = {"-Xmx256m", "-Djava.awt.headless=true"})
@Warmup(iterations = 2)
@Measurement(iterations = 3)
public class StrokeFileReadBench {
    @Param({"100000"})
    public int strokes;

    private Path dir;
    private Path folder;
    private Painting painting;

    @Setup(Level.Trial) public void write() throws IOException {
        dir = Files.createTempDirectory("treps-bench-io");
        folder = dir.resolve("painting");
        GeneratedStrokePainting.write(folder, strokes, Integer.MAX_VALUE);
        painting = PaintingFiles.open(folder);
    }

    @TearDown(Level.Trial) public void delete() throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) Files.delete(p);
        }
    }

    @Benchmark public int open() {
        return PaintingFiles.open(folder).strokeCount();
    }

    @Benchmark public long strokes() {
        long sum = 0;
        try (StrokeCursor c = painting.strokes()) {
            while (c.hasNext()) sum += c.next().width();
        }
        return sum;
    }

    @Benchmark public long strokesWithImages() {
        long sum = 0;
        try (StrokeCursor c = painting.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                sum += s.image().pixels()[0];
            }
        }
        return sum;
    }
}
