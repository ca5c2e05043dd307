package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;

/** The bundled samples: valid, the sizes samples/README.md promises, and what the current painter makes. */
class SamplesTest {
    private static final Path SAMPLES = Path.of("samples");

    @Test void mainSampleIsAFiveThousandStrokePaintingOfAbout1024x768() {
        Painting p = PaintingFiles.open(SAMPLES.resolve("astronaut-strokes"));
        assertThat(p.width()).isEqualTo(1024);
        assertThat(p.height()).isEqualTo(768);
        assertThat(p.strokeCount()).isGreaterThanOrEqualTo(5000);
        assertThat(p.stats().smoothStrokes()).isEqualTo(p.strokeCount());
    }

    @Test void smallSamplesOpen() {
        for (String name : new String[] {"chelsea-strokes", "coffee-strokes", "astronaut-dabs"}) {
            Painting p = PaintingFiles.open(SAMPLES.resolve(name));
            assertThat(p.width()).as(name).isEqualTo(320);
            assertThat(p.height()).as(name).isEqualTo(240);
            assertThat(p.strokeCount()).as(name).isBetween(250, 1500);
        }
    }

    @Test void committedSampleIsWhatThePainterMakesToday(@TempDir Path dir) throws IOException {
        // samples/make-samples.sh: coffee-strokes is painted with --strokes 300 --seed 1 --style expressionist
        RgbaImage photo = ImageFiles.read(SAMPLES.resolve("photos/coffee.jpg"));
        Path out = dir.resolve("coffee-strokes");
        PainterlyRenderer.paint(photo, new PainterlyRenderer.Settings(PainterlyStyle.EXPRESSIONIST, 300, 1), out, Progress.NONE);
        String hint = " differs from the committed sample: the painter changed, run samples/make-samples.sh";
        Path committed = SAMPLES.resolve("coffee-strokes");
        assertThat(Files.readAllBytes(out.resolve("painting.xml"))).as("painting.xml" + hint)
                .isEqualTo(Files.readAllBytes(committed.resolve("painting.xml")));
        // pixels, not PNG bytes: another JDK's zlib may deflate the same pixels differently
        for (String png : new String[] {"painting.png", "strokes-0.png"})
            assertThat(ImageFiles.read(out.resolve(png))).as(png + hint).isEqualTo(ImageFiles.read(committed.resolve(png)));
    }

    @Test void samplesStayWellUnderTwentyMegabytes() throws IOException {
        long bytes;
        try (Stream<Path> files = Files.walk(SAMPLES)) {
            bytes = files.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
        }
        assertThat(bytes).isLessThan(15L << 20);
    }
}
