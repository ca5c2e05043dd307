package org.treps.compose;

import java.util.List;
import java.util.NoSuchElementException;
import java.util.SplittableRandom;
import java.util.TreeSet;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;
import org.treps.model.StrokeImageSource;
import org.treps.model.StrokeSource;
import org.treps.model.StrokeStats;

/**
 * Seeded stroke paintings for tests and benchmarks: 64 brush-dab shapes (soft-edged ellipses with
 * bristle streaks) in one in-memory atlas page, placed at random. Strokes are generated as the cursor
 * asks for them, so a million-stroke painting costs no memory beyond the atlas.
 */
public final class SyntheticPaintings {
    private static final int CELL = 64, GRID = 8;

    private SyntheticPaintings() {}

    /** @param maxStroke the largest dab side in pixels (at most 64) */
    public static Painting generate(int width, int height, int strokes, int maxStroke, long seed) {
        int[][] shapes = new int[GRID * GRID][];
        RgbaImage atlas = atlas(Math.min(CELL, Math.max(4, maxStroke)), seed, shapes);
        StrokeImageSource images = StrokeImageSource.inMemory(List.of(atlas));
        StrokeSource source = new StrokeSource() {
            @Override public StrokeStats stats() {
                return new StrokeStats(strokes, strokes, 0, 1, new TreeSet<>());
            }

            @Override public StrokeCursor open() {
                return new StrokeCursor() {
                    int next;

                    @Override public boolean hasNext() { return next < strokes; }

                    @Override public Stroke next() {
                        if (next >= strokes) throw new NoSuchElementException();
                        SplittableRandom r = new SplittableRandom(seed * 0x9E3779B97F4A7C15L + next);
                        int shape = r.nextInt(GRID * GRID);
                        int w = shapes[shape][0], h = shapes[shape][1];
                        int x = r.nextInt(-w / 2, width - w / 2 + 1), y = r.nextInt(-h / 2, height - h / 2 + 1);
                        Stroke.Placement p = new Stroke.Placement(next, next, x, y, w, h, 0,
                                (shape % GRID) * CELL, (shape / GRID) * CELL, Stroke.NO_LAYER);
                        next++;
                        return new SimpleStroke(p, images);
                    }

                    @Override public void close() {}
                };
            }
        };
        return new Painting("synthetic-" + strokes, null, width, height, () -> paintColour(width, height, source), source);
    }

    /** The atlas page {@link #generate} uses for the same {@code maxStroke} and seed (to write the painting to disk). */
    public static RgbaImage atlasPage(int maxStroke, long seed) {
        return atlas(Math.min(CELL, Math.max(4, maxStroke)), seed, new int[GRID * GRID][]);
    }

    /** A small painting for golden images and unit tests: 96x64, 60 strokes of up to 24 px. */
    public static Painting small() {
        return generate(96, 64, 60, 24, 2010);
    }

    /** The colour image: the strokes alpha-blended over white canvas. */
    private static RgbaImage paintColour(int w, int h, StrokeSource source) {
        float[] r = new float[w * h], g = new float[w * h], b = new float[w * h];
        java.util.Arrays.fill(r, 1f);
        java.util.Arrays.fill(g, 1f);
        java.util.Arrays.fill(b, 1f);
        try (StrokeCursor c = source.open()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                int[] px = s.image().pixels();
                for (int row = 0; row < s.height(); row++)
                    for (int col = 0; col < s.width(); col++) {
                        int cx = s.x() + col, cy = s.y() + row;
                        if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
                        int p = px[row * s.width() + col];
                        float a = (p >>> 24) / 255f;
                        int i = cy * w + cx;
                        r[i] += (((p >> 16) & 0xFF) / 255f - r[i]) * a;
                        g[i] += (((p >> 8) & 0xFF) / 255f - g[i]) * a;
                        b[i] += ((p & 0xFF) / 255f - b[i]) * a;
                    }
            }
        }
        int[] out = new int[w * h];
        for (int i = 0; i < out.length; i++)
            out[i] = 0xFF000000 | Math.round(r[i] * 255) << 16 | Math.round(g[i] * 255) << 8 | Math.round(b[i] * 255);
        return new RgbaImage(w, h, out);
    }

    private static RgbaImage atlas(int maxSide, long seed, int[][] sizes) {
        SplittableRandom r = new SplittableRandom(seed);
        int[] px = new int[CELL * GRID * CELL * GRID];
        int stride = CELL * GRID;
        for (int s = 0; s < GRID * GRID; s++) {
            int w = r.nextInt(Math.max(2, maxSide / 3), maxSide + 1), h = r.nextInt(Math.max(2, maxSide / 3), maxSide + 1);
            double angle = r.nextDouble(Math.PI), streaks = 0.6 + r.nextDouble(1.5);
            int base = 0x404040 + r.nextInt(0xBFBFBF);
            int ox = (s % GRID) * CELL, oy = (s / GRID) * CELL;
            double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0, ca = Math.cos(angle), sa = Math.sin(angle);
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    double u = ((x - cx) * ca + (y - cy) * sa) / (w / 2.0), v = (-(x - cx) * sa + (y - cy) * ca) / (h / 2.0);
                    double d = Math.sqrt(u * u + v * v);
                    double alpha = Math.max(0, Math.min(1, (1 - d) * 4));
                    double shade = 0.75 + 0.25 * Math.sin(v * 9 * streaks + u);
                    int rr = (int) (((base >> 16) & 0xFF) * shade), gg = (int) (((base >> 8) & 0xFF) * shade), bb = (int) ((base & 0xFF) * shade);
                    px[(oy + y) * stride + ox + x] = (int) Math.round(alpha * 255) << 24 | rr << 16 | gg << 8 | bb;
                }
            sizes[s] = new int[] {w, h};
        }
        return new RgbaImage(stride, stride, px);
    }
}
