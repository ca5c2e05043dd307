package org.treps.ui;

import java.nio.file.Path;
import java.util.Random;
import org.treps.io.StrokeFileWriter;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/** A small seeded stroke painting written with the real writer: round dabs of paint, opaque unless asked. */
final class TestPaintings {
    private TestPaintings() {}

    static Path strokes(Path folder, int width, int height, int count) {
        return strokes(folder, width, height, count, 0xff);
    }

    /** As above with every dab's pixels of coverage {@code alpha} (0..255): thin paint, for the colour mixes. */
    static Path strokes(Path folder, int width, int height, int count, int alpha) {
        Random rnd = new Random(7);
        int side = 16;
        RgbaImage page = new RgbaImage(side * 4, side * 4);
        for (int k = 0; k < 16; k++) {
            int ox = (k % 4) * side, oy = (k / 4) * side, rgb = 0x202020 + rnd.nextInt(0xc0c0c0);
            for (int y = 0; y < side; y++)
                for (int x = 0; x < side; x++) {
                    double dx = x - side / 2.0 + 0.5, dy = y - side / 2.0 + 0.5;
                    if (dx * dx + dy * dy < (side / 2.0) * (side / 2.0)) page.setArgb(ox + x, oy + y, alpha << 24 | rgb);
                }
        }
        RgbaImage colour = new RgbaImage(width, height);
        for (int i = 0; i < colour.pixels().length; i++) colour.pixels()[i] = 0xff000000 | rnd.nextInt(1 << 24);
        StrokeImageSource images = StrokeImageSource.inMemory(java.util.List.of(page));
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, width, height)) {
            w.colourImage(colour);
            w.atlasPage(0, page);
            for (int i = 0; i < count; i++) {
                int k = rnd.nextInt(16);
                Placement p = new Placement(i, i, rnd.nextInt(width - side), rnd.nextInt(height - side), side, side,
                        0, (k % 4) * side, (k / 4) * side, Stroke.NO_LAYER);
                w.stroke(new SimpleStroke(p, images));
            }
        }
        return folder;
    }
}
