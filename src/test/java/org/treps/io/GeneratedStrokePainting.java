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

/**
 * A large seeded stroke painting for the heap test and the reader benchmark: 1024x768, six 512x512
 * atlas pages, a third of the strokes smooth, four layers.
 */
public final class GeneratedStrokePainting {
    private static final int PAGES = 6;
    private static final int PAGE_SIDE = 512;

    private GeneratedStrokePainting() {}

    public static final class Expected {
        public int smooth;
        public long points;
        public final List<String> images = new ArrayList<>();
    }

    /** Streams the strokes to the writer; pages are used in runs with some hopping back, as a painter would. */
    public static Expected write(Path folder, int count, int sample) {
        Random rnd = new Random(20101);
        List<RgbaImage> pages = new ArrayList<>();
        for (int i = 0; i < PAGES; i++) pages.add(pattern(i));
        StrokeImageSource images = StrokeImageSource.inMemory(pages);
        Expected e = new Expected();
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 1024, 768)) {
            w.colourImage(new RgbaImage(1024, 768));
            for (int i = 0; i < PAGES; i++) w.atlasPage(i, pages.get(i));
            for (int i = 0; i < count; i++) {
                int page = rnd.nextInt(10) == 0 ? rnd.nextInt(PAGES) : (int) ((long) i * PAGES / count);
                int sw = 4 + rnd.nextInt(40);
                int sh = 4 + rnd.nextInt(30);
                Placement pl = new Placement(i, i, rnd.nextInt(1100) - 40, rnd.nextInt(800) - 16, sw, sh, page,
                        rnd.nextInt(PAGE_SIDE - sw), rnd.nextInt(PAGE_SIDE - sh), rnd.nextInt(4));
                Stroke s;
                if (rnd.nextInt(3) == 0) {
                    int n = 2 + rnd.nextInt(3);
                    List<ControlPoint> pts = new ArrayList<>(n);
                    for (int k = 0; k < n; k++) pts.add(new ControlPoint(rnd.nextInt(10240) / 10.0, rnd.nextInt(7680) / 10.0, rnd.nextInt(11) / 10.0));
                    s = new SmoothStroke(pl, images, rnd.nextInt(1 << 24), 2 + rnd.nextInt(30), pts);
                    e.smooth++;
                    e.points += n;
                } else {
                    s = new SimpleStroke(pl, images);
                }
                w.stroke(s);
                if (i % sample == 0) e.images.add("image " + i + " " + java.util.Arrays.hashCode(s.image().pixels()));
            }
        }
        return e;
    }

    /** A page every rectangle of which differs, yet compresses well (PNG's filters like gradients). */
    private static RgbaImage pattern(int page) {
        int[] px = new int[PAGE_SIDE * PAGE_SIDE];
        for (int y = 0; y < PAGE_SIDE; y++)
            for (int x = 0; x < PAGE_SIDE; x++)
                px[y * PAGE_SIDE + x] = ((x * 3 + page * 40) & 0xFF) << 24 | (x & 0xFF) << 16 | (y & 0xFF) << 8 | ((x ^ y) + page) & 0xFF;
        return new RgbaImage(PAGE_SIDE, PAGE_SIDE, px);
    }

}
