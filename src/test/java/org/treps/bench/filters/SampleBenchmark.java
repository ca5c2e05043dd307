package org.treps.bench.filters;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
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
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;
import org.treps.model.StrokeImageSource;
import org.treps.model.StrokeSource;

/**
 * Standard and Complex on the bundled 5,000-stroke sample (samples/astronaut-strokes, 1024x768), run
 * from the project folder. {@code disk}: every build streams the stroke file and decodes its atlas
 * pages again; {@code memory}: the strokes' pixels are read once beforehand, as the seed's figures were.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class SampleBenchmark {
    @Param({"standard", "complex"}) public String chain;
    @Param({"memory", "disk"}) public String source;

    private Painting painting;
    private FilterChain filterChain;
    private BuildOptions options;

    @Setup public void setUp() {
        Painting onDisk = PaintingFiles.open(Path.of("samples/astronaut-strokes"));
        painting = source.equals("disk") ? onDisk : inMemory(onDisk);
        filterChain = ChainPresets.load(chain);
        options = BuildOptions.defaults();
    }

    /** Each stroke's pixels become their own in-memory page. */
    public static Painting inMemory(Painting p) {
        List<RgbaImage> pages = new ArrayList<>();
        List<Stroke.Placement> placements = new ArrayList<>();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                placements.add(new Stroke.Placement(s.id(), s.index(), s.x(), s.y(), s.width(), s.height(), pages.size(), 0, 0, s.layer()));
                pages.add(s.image());
            }
        }
        StrokeImageSource images = StrokeImageSource.inMemory(pages);
        List<Stroke> strokes = new ArrayList<>();
        for (Stroke.Placement pl : placements) strokes.add(new SimpleStroke(pl, images));
        RgbaImage colour = p.colour();
        return new Painting(p.name(), p.source(), p.width(), p.height(), () -> colour, StrokeSource.inMemory(strokes, pages.size()));
    }

    @Benchmark public Surface build() {
        return SurfaceBuilder.build(painting, filterChain, options);
    }
}
