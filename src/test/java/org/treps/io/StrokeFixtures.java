package org.treps.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.treps.model.RgbaImage;

/**
 * Lays out a fixture from src/test/resources/strokefiles/ as a painting folder: the xml becomes
 * painting.xml next to an 8x6 painting.png and two atlas pages, strokes-0.png (64x64) and
 * strokes-1.png (32x16), garbage.png, which is text, and huge.png, whose header claims 100000x100000. A file outside.png sits in the parent folder so that an escaping name
 * would find something if it were followed.
 */
final class StrokeFixtures {
    private StrokeFixtures() {}

    static Path folderFor(String fixture, Path dir) {
        try {
            Path folder = Files.createDirectories(dir.resolve(fixture.replace(".xml", "")));
            try (InputStream in = StrokeFixtures.class.getResourceAsStream("/strokefiles/" + fixture)) {
                if (in == null) throw new IllegalArgumentException("no fixture " + fixture);
                Files.copy(in, folder.resolve("painting.xml"));
            }
            Random rnd = new Random(fixture.hashCode());
            ImageFiles.writePng(SamplePaintings.noise(rnd, 8, 6), folder.resolve("painting.png"));
            ImageFiles.writePng(SamplePaintings.noise(rnd, 64, 64), folder.resolve("strokes-0.png"));
            ImageFiles.writePng(SamplePaintings.noise(rnd, 32, 16), folder.resolve("strokes-1.png"));
            ImageFiles.writePng(new RgbaImage(8, 6), dir.resolve("outside.png"));
            Files.writeString(folder.resolve("garbage.png"), "this is text, not a PNG");
            Files.write(folder.resolve("huge.png"), PlainImageImportTest.pngHeaderOnly(100_000, 100_000));
            return folder;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
