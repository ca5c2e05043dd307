package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/** Atlas pages are decoded once and dropped after the last stroke that uses them. */
class AtlasPageReleaseTest {
    @TempDir Path dir;

    /** Pages used in this order by consecutive strokes. */
    private static final int[] PAGE_OF_STROKE = {0, 0, 1, 0, 1, 2, 2, 2};

    @Test void eachPageIsDecodedOnceAndReleasedAfterItsLastUse() {
        Path xml = write().resolve("painting.xml");
        StrokeFileScan.Result scan = StrokeFileScan.scan(xml);
        assertThat(scan.pages().get(0).lastUse()).isEqualTo(3);
        assertThat(scan.pages().get(1).lastUse()).isEqualTo(4);
        assertThat(scan.pages().get(2).lastUse()).isEqualTo(7);
        assertThat(scan.pages().get(3).lastUse()).isEqualTo(-1); // declared, never used

        List<Integer> held = new ArrayList<>();
        try (StrokeFileCursor cursor = new StrokeFileCursor(scan)) {
            while (cursor.hasNext()) {
                cursor.next().image();
                held.add(cursor.pages().pagesHeld());
            }
            assertThat(cursor.pages().decodes()).isEqualTo(3);
        }
        // page 0 goes when stroke 4 is handed out, page 1 when stroke 5 is; the unused page 3 is never decoded
        assertThat(held).containsExactly(1, 1, 2, 2, 1, 1, 1, 1);
    }

    @Test void aStrokeReadAgainLaterStillGetsItsPixels() {
        Path folder = write();
        StrokeFileScan.Result scan = StrokeFileScan.scan(folder.resolve("painting.xml"));
        try (StrokeFileCursor cursor = new StrokeFileCursor(scan)) {
            Stroke first = cursor.next();
            RgbaImage before = first.image();
            while (cursor.hasNext()) cursor.next().image();
            assertThat(first.image()).isEqualTo(before); // its page was released, so it is decoded again
            assertThat(cursor.pages().decodes()).isEqualTo(4);
        }
    }

    private Path write() {
        Random rnd = new Random(11);
        List<RgbaImage> pages = new ArrayList<>();
        for (int i = 0; i < 4; i++) pages.add(SamplePaintings.noise(rnd, 16, 16));
        StrokeImageSource images = StrokeImageSource.inMemory(pages);
        Path folder = dir.resolve("pages");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 20, 20)) {
            w.colourImage(new RgbaImage(20, 20));
            for (int i = 0; i < pages.size(); i++) w.atlasPage(i, pages.get(i));
            for (int i = 0; i < PAGE_OF_STROKE.length; i++)
                w.stroke(new SimpleStroke(new Placement(i, i, i, i, 4, 4, PAGE_OF_STROKE[i], i, i, Stroke.NO_LAYER), images));
        }
        return folder;
    }
}
