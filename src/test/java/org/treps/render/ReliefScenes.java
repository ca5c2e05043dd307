package org.treps.render;

import java.util.Random;
import org.treps.filters.NormalMapFilter;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/** Height fields with known geometry for the relief tests, and their normals computed at the same depth. */
final class ReliefScenes {
    private ReliefScenes() {}

    interface Shape { boolean raised(int x, int y); }

    static HeightMap field(int w, int h, Shape shape) {
        HeightMap m = new HeightMap(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) m.set(x, y, shape.raised(x, y) ? 1 : 0);
        return m;
    }

    /** A wall {@code width} px wide across the whole height, starting at column {@code x0}. */
    static HeightMap wall(int w, int h, int x0, int width) { return field(w, h, (x, y) -> x >= x0 && x < x0 + width); }

    /** A square plateau of side {@code side} centred on the canvas. */
    static HeightMap plateau(int w, int h, int side) {
        int x0 = (w - side) / 2, y0 = (h - side) / 2;
        return field(w, h, (x, y) -> x >= x0 && x < x0 + side && y >= y0 && y < y0 + side);
    }

    /** Open paint everywhere but a square pit of side {@code side} at the centre. */
    static HeightMap pit(int w, int h, int side) {
        HeightMap p = plateau(w, h, side);
        for (int i = 0; i < p.data().length; i++) p.data()[i] = 1 - p.data()[i];
        return p;
    }

    /** Smooth random blobs: a painting-like field for GPU-versus-CPU comparisons. */
    static HeightMap blobs(int w, int h, long seed) { return blobs(w, h, seed, 12); }

    /** {@code count} smooth random blobs (seeded): more of them, more of the canvas in shadow. */
    static HeightMap blobs(int w, int h, long seed, int count) {
        Random r = new Random(seed);
        HeightMap m = new HeightMap(w, h);
        for (int b = 0; b < count; b++) {
            double cx = r.nextDouble() * w, cy = r.nextDouble() * h, rad = 4 + r.nextDouble() * 10, peak = 0.3 + 0.7 * r.nextDouble();
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    double d2 = ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy)) / (rad * rad);
                    if (d2 < 1) m.set(x, y, (float) Math.max(m.get(x, y), peak * (1 - d2) * (1 - d2)));
                }
        }
        return m;
    }

    /** The normals the build would make of {@code heights} at {@code depth} px. */
    static NormalMap normals(HeightMap heights, double depth) {
        return new NormalMapFilter(NormalMapFilter.Method.FOUR_CROSS, depth, org.treps.filters.Edges.CLAMP, org.treps.model.YAxis.UP)
                .normals(heights);
    }

    /** Seeded grey noise in 4x4 blocks: texture for the correlation to lock onto. */
    static RgbaImage noise(int w, int h, long seed) {
        Random r = new Random(seed);
        int bw = (w + 3) / 4, bh = (h + 3) / 4;
        int[] blocks = new int[bw * bh];
        for (int i = 0; i < blocks.length; i++) blocks[i] = 60 + r.nextInt(180);
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int g = blocks[(y / 4) * bw + x / 4];
                px[y * w + x] = 0xff000000 | g << 16 | g << 8 | g;
            }
        return new RgbaImage(w, h, px);
    }

    /**
     * The shift (dx, dy) within ±{@code reach} px that best matches {@code patch} of {@code before} (x0,y0,x1,y1) to
     * {@code after}, by normalised cross-correlation of brightness.
     */
    static int[] bestShift(RgbaImage before, RgbaImage after, int x0, int y0, int x1, int y1, int reach) {
        double best = -2;
        int[] shift = {0, 0};
        for (int dy = -reach; dy <= reach; dy++)
            for (int dx = -reach; dx <= reach; dx++) {
                double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
                int n = 0;
                for (int y = y0; y < y1; y++)
                    for (int x = x0; x < x1; x++) {
                        int ax = x + dx, ay = y + dy;
                        if (ax < 0 || ay < 0 || ax >= after.width() || ay >= after.height()) continue;
                        double a = before.argb(x, y) & 0xff, b = after.argb(ax, ay) & 0xff;
                        sa += a; sb += b; saa += a * a; sbb += b * b; sab += a * b; n++;
                    }
                double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
                double ncc = cov / Math.sqrt(Math.max(va * vb, 1e-9));
                if (ncc > best) { best = ncc; shift = new int[] {dx, dy}; }
            }
        return shift;
    }
}
