package org.treps.painterly;

/**
 * The canvas being painted: colour planes over a ground colour, plus how much paint covers each pixel.
 * Uncovered pixels count as infinitely wrong, as in Hertzmann's paper, so the first layer covers everything.
 */
final class PaintCanvas {
    /** Paint coverage below which a pixel still shows the ground. */
    static final float COVERED = 0.5f;

    final ColourPlanes colour;
    final float[] cover;

    PaintCanvas(int width, int height, float[] groundRgb) {
        colour = new ColourPlanes(width, height);
        java.util.Arrays.fill(colour.r, groundRgb[0]);
        java.util.Arrays.fill(colour.g, groundRgb[1]);
        java.util.Arrays.fill(colour.b, groundRgb[2]);
        cover = new float[width * height];
    }

    int width() { return colour.width; }
    int height() { return colour.height; }

    /** Straight-alpha "over": the stroke lands on top of what is there (strokes arrive back to front). */
    void composite(StrokeImage s) {
        int w = colour.width;
        float[] r = colour.r, g = colour.g, b = colour.b;
        int[] px = s.argb();
        for (int y = 0; y < s.height(); y++) {
            int src = y * s.width();
            int dst = (s.y() + y) * w + s.x();
            for (int x = 0; x < s.width(); x++) {
                int p = px[src + x];
                int alpha = p >>> 24;
                if (alpha == 0) continue;
                float a = alpha / 255f, keep = 1 - a;
                int k = dst + x;
                r[k] = r[k] * keep + ((p >>> 16) & 0xFF) * a;
                g[k] = g[k] * keep + ((p >>> 8) & 0xFF) * a;
                b[k] = b[k] * keep + (p & 0xFF) * a;
                cover[k] = a + cover[k] * keep;
            }
        }
    }

    /** Per-pixel RGB distance between {@code reference} and the canvas; +infinity where no paint lies yet. */
    float[] difference(ColourPlanes reference) {
        float[] d = new float[cover.length];
        for (int i = 0; i < d.length; i++) {
            if (cover[i] < COVERED) {
                d[i] = Float.POSITIVE_INFINITY;
                continue;
            }
            float dr = reference.r[i] - colour.r[i], dg = reference.g[i] - colour.g[i], db = reference.b[i] - colour.b[i];
            d[i] = (float) Math.sqrt(dr * dr + dg * dg + db * db);
        }
        return d;
    }
}
