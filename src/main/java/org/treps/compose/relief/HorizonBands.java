package org.treps.compose.relief;

import java.util.stream.IntStream;

/**
 * The horizons {@link HorizonBaker#bake} gives, handed out a band of rows at a time from the top, for a canvas too
 * large to hold its heights as floats, its eight byte planes and its two words a texel all at once (a 16k painting's
 * web page: docs/performance.md). The azimuths that look down the image are swept from the bottom first, which needs
 * every row, so their three planes are kept (3 bytes a texel); the other five follow the bands down, their sweeps
 * ({@link HorizonSweep}, the bake's own steps) carrying their hulls from band to band. No occlusion map: the caller
 * that wants one bakes whole.
 */
public final class HorizonBands {
    /** Heights of rows [y0, y1), row-major, into {@code out} from its start. */
    @FunctionalInterface
    public interface Heights {
        void rows(int y0, int y1, float[] out);
    }

    private final int width, height, band;
    private final Heights heights;
    private final HorizonSweep[] sweeps = new HorizonSweep[HorizonMap.DIRECTIONS];
    /** The planes of the azimuths swept bottom-up, whole; null for the others. */
    private final byte[][] kept = new byte[HorizonMap.DIRECTIONS][];
    private final float[] rows;
    private final byte[][] planes = new byte[HorizonMap.DIRECTIONS][];
    private int next;

    /** Sweeps the bottom-up azimuths of a {@code width x height} field at {@code depthPx} now, reading {@code band} rows of heights at a time. */
    public HorizonBands(int width, int height, double depthPx, Heights heights, int band) {
        if (!(depthPx >= 0 && Double.isFinite(depthPx))) throw new IllegalArgumentException("depth must be 0 or more pixels, was " + depthPx);
        this.width = width;
        this.height = height;
        this.band = band;
        this.heights = heights;
        this.rows = new float[band * width];
        for (int k = 0; k < HorizonMap.DIRECTIONS; k++) {
            sweeps[k] = new HorizonSweep(width, height, depthPx, k);
            if (sweeps[k].bottomUp()) kept[k] = new byte[width * height];
            else planes[k] = new byte[band * width];
        }
        for (int end = height; end > 0; end -= band) {
            int y0 = Math.max(0, end - band), y1 = end;
            heights.rows(y0, y1, rows);
            IntStream.range(0, HorizonMap.DIRECTIONS).filter(k -> kept[k] != null).parallel().forEach(k -> {
                for (int y = y1 - 1; y >= y0; y--) sweeps[k].next(rows, (y - y0) * width, kept[k], y * width);
            });
        }
        // their hulls, a stack a line, are spent
        for (int k = 0; k < HorizonMap.DIRECTIONS; k++) if (kept[k] != null) sweeps[k] = null;
    }

    public int width() { return width; }
    public int height() { return height; }

    /** The rows the next {@link #next} call gives: the band, fewer at the bottom. */
    public int nextRows() { return Math.min(band, height - next); }

    /**
     * The next band's horizons as the bake packs them (azimuths 0..3 in {@code low}, 4..7 in {@code high}, from the
     * arrays' starts); returns its first row.
     */
    public int next(int[] low, int[] high) {
        int y0 = next, n = nextRows();
        if (n <= 0) throw new IllegalStateException("every row of the " + height + " has been given");
        heights.rows(y0, y0 + n, rows);
        IntStream.range(0, HorizonMap.DIRECTIONS).filter(k -> kept[k] == null).parallel().forEach(k -> {
            for (int r = 0; r < n; r++) sweeps[k].next(rows, r * width, planes[k], r * width);
        });
        for (int r = 0; r < n; r++)
            for (int x = 0, i = r * width, at = (y0 + r) * width + x; x < width; x++, i++, at++) {
                int lo = 0, hi = 0;
                for (int k = 0; k < HorizonMap.DIRECTIONS; k++) {
                    int b = (kept[k] != null ? kept[k][at] : planes[k][i]) & 0xff;
                    if (k < 4) lo |= b << HorizonMap.SHIFTS[k]; else hi |= b << HorizonMap.SHIFTS[k - 4];
                }
                low[i] = lo;
                high[i] = hi;
            }
        next += n;
        return y0;
    }
}
