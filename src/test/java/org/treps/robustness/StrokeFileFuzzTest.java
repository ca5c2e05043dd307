package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.DictionaryFile;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Tag;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Fuzzes the stroke-file reader: the bytes become painting.xml in a folder holding an 8x6 painting.png and two
 * small atlas pages. The only acceptable outcomes are a painting whose every stroke can be read, or the project's
 * BadInputException with a one-line message. {@code mvn verify} replays the seed corpus
 * (src/test/resources/org/treps/robustness/StrokeFileFuzzTestInputs/); {@code JAZZER_FUZZ=1} fuzzes (docs/robustness.md).
 */
@Tag("fuzz")
class StrokeFileFuzzTest {
    private static Path folder;

    private static synchronized Path folder() throws IOException {
        if (folder == null) {
            Path f = Files.createTempDirectory("treps-fuzz-painting");
            ImageFiles.writePng(new RgbaImage(8, 6), f.resolve("painting.png"));
            ImageFiles.writePng(new RgbaImage(64, 64), f.resolve("strokes-0.png"));
            ImageFiles.writePng(new RgbaImage(32, 16), f.resolve("strokes-1.png"));
            Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                for (String name : new String[] {"painting.xml", "painting.png", "strokes-0.png", "strokes-1.png", ""})
                    f.resolve(name).toFile().delete();
            }));
            folder = f;
        }
        return folder;
    }

    @FuzzTest(maxDuration = "60s")
    @DictionaryFile(resourcePath = "stroke-file.dict")
    void strokeFile(byte[] xml) throws IOException {
        Path dir = folder();
        Path file = dir.resolve("painting.xml");
        Files.write(file, xml);
        try {
            Painting p = PaintingFiles.open(dir);
            long read = 0;
            try (StrokeCursor c = p.strokes()) {
                while (c.hasNext()) {
                    Stroke s = c.next();
                    assertThat(s.image().pixels()).hasSize(s.width() * s.height());
                    read++;
                }
            }
            assertThat(read).isEqualTo(p.strokeCount());
            assertThat(p.colour().width()).isEqualTo(p.width());
        } catch (BadInputException e) {
            assertThat(e.getMessage()).isNotBlank().doesNotContain("\n").hasSizeLessThan(2000);
        }
    }
}
