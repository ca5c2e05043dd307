package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;

class StrokeFileWriterTest {
    @TempDir Path dir;

    @Test void anAbortedWriteLeavesThePreviousPaintingXmlAndNoTempFile() throws Exception {
        SamplePaintings first = SamplePaintings.random(1, 20, 20, 1, 16, 10);
        Path folder = first.writeTo(dir.resolve("p"), false);
        byte[] before = Files.readAllBytes(folder.resolve("painting.xml"));

        StrokeFileWriter w = StrokeFileWriter.create(folder, 20, 20);
        w.stroke(first.strokes.get(0));
        w.abort();
        w.close();

        assertThat(Files.readAllBytes(folder.resolve("painting.xml"))).isEqualTo(before);
        try (Stream<Path> files = Files.list(folder)) {
            assertThat(files.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(".part"));
        }
        assertThat(PaintingFiles.open(folder).strokeCount()).isEqualTo(10);
    }

    @Test void untilCloseThePreviousPaintingXmlStaysInPlace() throws Exception {
        SamplePaintings first = SamplePaintings.random(2, 20, 20, 1, 16, 3);
        Path folder = first.writeTo(dir.resolve("q"), false);
        byte[] before = Files.readAllBytes(folder.resolve("painting.xml"));
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 20, 20)) {
            w.colourImage(new RgbaImage(20, 20));
            assertThat(Files.readAllBytes(folder.resolve("painting.xml"))).isEqualTo(before);
        }
        assertThat(PaintingFiles.open(folder).strokeCount()).isZero();
    }

    @Test void aSizeTheReaderWouldRefuseIsRefusedAtOnce() {
        assertThatThrownBy(() -> StrokeFileWriter.create(dir.resolve("big"), 100_000, 100_000))
                .isInstanceOf(BadInputException.class).hasMessageContaining("exceeds the largest side");
        assertThat(dir.resolve("big")).doesNotExist();
    }
}
