package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.Painting;
import org.treps.model.Progress;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * A small painting.xml is read once: the checking pass keeps its strokes and every open hands out the
 * same strokes, pixels and points as the re-parsing path that large files take.
 */
class StrokeFileOnePassTest {
    @TempDir Path dir;

    @Test void keptStrokesEqualReparsedOnes() {
        Path folder = dir.resolve("p");
        GeneratedStrokePainting.write(folder, 2_000, 1_000);
        Path xml = folder.resolve(StrokeFileWriter.XML_NAME);

        assertThat(StrokeFileScan.scan(xml).strokes()).hasSize(2_000);
        assertThat(StrokeFileScan.scan(xml, Progress.NONE, 0).strokes()).isNull();

        List<String> kept = describe(StrokeFileReader.read(xml));
        List<String> reparsed = describe(StrokeFileReader.read(xml, Progress.NONE, 0));
        assertThat(kept).hasSize(2_000).containsExactlyElementsOf(reparsed);
    }

    @Test void pagesDecodedDuringTheScanServeTheFirstOpenOnly() {
        Path folder = dir.resolve("p");
        GeneratedStrokePainting.write(folder, 1_500, 1_000);
        Painting toBuild = PaintingFiles.openToBuild(folder);
        List<String> plain = describe(PaintingFiles.open(folder));
        assertThat(describe(toBuild)).containsExactlyElementsOf(plain);
        // a second open decodes its pages itself, the same
        assertThat(describe(toBuild)).containsExactlyElementsOf(plain);
        try (StrokeFileCursor c = (StrokeFileCursor) PaintingFiles.openToBuild(folder).strokes()) {
            while (c.hasNext()) c.next().image();
            assertThat(c.pages().decodes()).as("each page decoded once, early or not").isEqualTo(6);
        }
    }

    @Test void keptStrokesNeedNoSecondReadOfTheFile() throws Exception {
        Path folder = dir.resolve("p");
        GeneratedStrokePainting.write(folder, 300, 1_000);
        Path xml = folder.resolve(StrokeFileWriter.XML_NAME);
        Painting painting = StrokeFileReader.read(xml);
        List<String> before = describe(painting);

        // truncated after the check: a second parse would fail on it
        Files.write(xml, Arrays.copyOf(Files.readAllBytes(xml), 200));
        assertThat(describe(painting)).containsExactlyElementsOf(before);
    }

    /** Every stroke of one open, as text: placement, points of a smooth stroke, and a hash of its pixels. */
    private static List<String> describe(Painting painting) {
        List<String> out = new ArrayList<>();
        try (StrokeCursor c = painting.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                String points = s instanceof SmoothStroke smooth ? smooth.points() + " " + smooth.colourRgb() + " " + smooth.brushSize() : "simple";
                out.add(s.placement() + " " + points + " " + Arrays.hashCode(s.image().pixels()));
            }
        }
        return out;
    }
}
