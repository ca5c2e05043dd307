package org.treps.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.treps.model.ControlPoint;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/** Seeded stroke paintings for the io tests, written with the real {@link StrokeFileWriter}. */
final class SamplePaintings {
    final int width;
    final int height;
    final RgbaImage colour;
    final List<RgbaImage> pages = new ArrayList<>();
    final List<Stroke> strokes = new ArrayList<>();

    private SamplePaintings(int width, int height, RgbaImage colour) {
        this.width = width;
        this.height = height;
        this.colour = colour;
    }

    /** {@code count} strokes over {@code pageCount} random atlas pages, half of them smooth, some with layers. */
    static SamplePaintings random(long seed, int width, int height, int pageCount, int pageSide, int count) {
        Random rnd = new Random(seed);
        SamplePaintings p = new SamplePaintings(width, height, noise(rnd, width, height));
        for (int i = 0; i < pageCount; i++) p.pages.add(noise(rnd, pageSide, pageSide));
        StrokeImageSource images = StrokeImageSource.inMemory(p.pages);
        for (int i = 0; i < count; i++) {
            int w = 1 + rnd.nextInt(Math.min(40, pageSide));
            int h = 1 + rnd.nextInt(Math.min(30, pageSide));
            int page = rnd.nextInt(pageCount);
            Placement pl = new Placement(i * 3 + rnd.nextInt(3), i, rnd.nextInt(width + 40) - 20, rnd.nextInt(height + 40) - 20,
                    w, h, page, rnd.nextInt(pageSide - w + 1), rnd.nextInt(pageSide - h + 1), rnd.nextInt(4) == 0 ? Stroke.NO_LAYER : rnd.nextInt(3));
            if (rnd.nextBoolean()) {
                p.strokes.add(new SimpleStroke(pl, images));
            } else {
                List<ControlPoint> pts = new ArrayList<>();
                int n = 1 + rnd.nextInt(4);
                for (int k = 0; k < n; k++) pts.add(new ControlPoint(rnd.nextDouble() * width, rnd.nextDouble() * height, rnd.nextDouble()));
                p.strokes.add(new SmoothStroke(pl, images, rnd.nextInt(1 << 24), rnd.nextDouble() * 20, pts));
            }
        }
        return p;
    }

    static RgbaImage noise(Random rnd, int w, int h) {
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) px[i] = rnd.nextInt();
        return new RgbaImage(w, h, px);
    }

    /** Writes the painting folder; atlas pages after the strokes when {@code atlasLast}, as the writer allows. */
    Path writeTo(Path folder, boolean atlasLast) {
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, width, height)) {
            w.colourImage(colour);
            if (!atlasLast) for (int i = 0; i < pages.size(); i++) w.atlasPage(i, pages.get(i));
            for (Stroke s : strokes) w.stroke(s);
            if (atlasLast) for (int i = 0; i < pages.size(); i++) w.atlasPage(i, pages.get(i));
        }
        return folder;
    }
}
