package org.treps.bench.compose;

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
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.compose.colour.FloatKmCanvas;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * The colour canvases alone, on one thread: the 5,200 strokes of samples/astronaut-strokes (pixels read beforehand)
 * laid on a fresh 1024x768 canvas and turned into the image. {@code km} is the product's 16-bit canvas, {@code km17}
 * the 17-float reference it replaced ({@link FloatKmCanvas}), {@code alpha} the sRGB over. Each operation fits the
 * paints' spectra again (a fresh canvas keeps none), as a build does. Run from the project folder:
 * {@code mvn -Pbench test-compile exec:exec -Dbench.args="KmCanvasBenchmark"}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx2g")
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class KmCanvasBenchmark {
    @Param({"alpha", "km", "km17"}) public String canvas;

    private final List<Stroke> strokes = new ArrayList<>();
    private final List<RgbaImage> images = new ArrayList<>();
    private int width, height;

    @Setup public void setUp() {
        Painting p = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
        width = p.width();
        height = p.height();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                strokes.add(s);
                images.add(s.image());
            }
        }
    }

    @Benchmark public RgbaImage composite() {
        ColourCanvas c = canvas.equals("km17") ? new FloatKmCanvas(width, height, ColourCanvas.WHITE)
                : ColourMix.parse(canvas).canvas(width, height, ColourCanvas.WHITE);
        for (int i = 0; i < strokes.size(); i++) c.paint(images.get(i), strokes.get(i).x(), strokes.get(i).y());
        return c.image();
    }
}
