package org.treps.compose.colour;

import java.util.HashMap;
import java.util.Map;
import org.treps.model.RgbaImage;

/**
 * {@link ColourMix#KM}: the canvas holds, per pixel, the paint's K/S spectrum ({@link Spectra#BANDS} values) and its
 * scattering. A stroke pixel of coverage a is new paint at concentration a: by Duncan's rule the K/S spectrum moves
 * towards the stroke's by {@link KubelkaMunk#weight} and the scattering becomes {@code a s_new + (1 - a) s_old}.
 * Paints are fitted once per colour and kept, up to {@link #MAX_PAINTS} of them: the main sample has 48,453 colours,
 * a large painting may have millions, and each kept paint costs about 110 bytes.
 *
 * <p>The 17 values are stored as {@link UnsignedHalf} codes, 34 bytes a pixel (544 MiB at 4096x4096, where 17 floats
 * took 1.1 GB), mixed in float and rounded back with a dither so that many faint coats add up as they would in float;
 * one array per row, so no single allocation needs half the heap. Against 17 floats the samples' colours move by at
 * most 0.02 CIEDE2000, which changes some pixels by one level (docs/colour.md, docs/decisions/km-canvas-16-bit.md).
 */
final class KmCanvas implements ColourCanvas {
    private static final int BANDS = Spectra.BANDS;
    /** Codes a pixel: the K/S bands, then the scattering. */
    private static final int STRIDE = BANDS + 1;
    private final int width, height;
    /**
     * Beyond this many kept paints the cache starts again (about 29 MB at the limit): a fit is a pure function of the
     * colour, so this costs time, never a different colour, and a 1 GB build stays inside its heap.
     */
    static final int MAX_PAINTS = 1 << 18;
    private final short[][] rows;
    /** Each paint's 17 codes: mixing works on what the canvas can hold, so paint over itself stays put. */
    private final Map<Integer, short[]> paints = new HashMap<>();
    private final int maxPaints;
    /**
     * The dither's SplitMix64 state. Seeded, and drawn in paint order on one thread, so a painting's colours are the
     * same on every run and for any thread count.
     */
    private long randomState = 26;

    KmCanvas(int width, int height, int groundRgb) {
        this(width, height, groundRgb, MAX_PAINTS);
    }

    /** With a cache of at most {@code maxPaints} paints (tests use a small one). */
    KmCanvas(int width, int height, int groundRgb, int maxPaints) {
        this.width = width;
        this.height = height;
        this.maxPaints = maxPaints;
        short[] ground = paint(groundRgb);
        rows = new short[height][];
        for (int y = 0; y < height; y++) {
            short[] row = new short[Math.multiplyExact(width, STRIDE)];
            for (int x = 0; x < width; x++) System.arraycopy(ground, 0, row, x * STRIDE, STRIDE);
            rows[y] = row;
        }
    }

    @Override public void paint(RgbaImage stroke, int x, int y) {
        int sw = stroke.width();
        int[] px = stroke.pixels();
        int x0 = Math.max(0, -x), x1 = Math.min(sw, width - x);
        int y0 = Math.max(0, -y), y1 = Math.min(stroke.height(), height - y);
        int lastRgb = -1;
        short[] code = null;
        // the current paint decoded; strokes are runs of few colours, so this is seldom redone
        float[] paint = new float[STRIDE];
        for (int row = y0; row < y1; row++) {
            int src = row * sw;
            short[] dst = rows[y + row];
            for (int col = x0; col < x1; col++) {
                int p = px[src + col];
                int alpha = p >>> 24;
                if (alpha == 0) continue;
                int rgb = p & 0xFFFFFF;
                if (rgb != lastRgb) {
                    code = paint(rgb);
                    for (int i = 0; i < STRIDE; i++) paint[i] = UnsignedHalf.decode(code[i]);
                    lastRgb = rgb;
                }
                int k = (x + col) * STRIDE;
                if (alpha == 255) {
                    System.arraycopy(code, 0, dst, k, STRIDE);
                    continue;
                }
                float c = alpha / 255f, s = paint[BANDS], old = UnsignedHalf.decode(dst[k + BANDS]);
                float w = KubelkaMunk.weight(c, s, old), keep = 1 - w;
                long random = 0;
                for (int i = 0; i < BANDS; i++) {
                    // four 12-bit dithers from each 64-bit draw
                    if ((i & 3) == 0) random = nextRandom();
                    int dither = (int) (random >>> ((i & 3) << 4)) & 0xFFF;
                    dst[k + i] = UnsignedHalf.encode(UnsignedHalf.decode(dst[k + i]) * keep + paint[i] * w, dither);
                }
                dst[k + BANDS] = UnsignedHalf.encode(c * s + (1 - c) * old, (int) nextRandom() & 0xFFF);
            }
        }
    }

    @Override public RgbaImage image() {
        int[] out = new int[width * height];
        float[] ks = new float[BANDS];
        double[] scratch = new double[BANDS], rgb = new double[3];
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++) {
                linear(x, y, ks, scratch, rgb);
                out[y * width + x] = 0xFF000000 | Srgb.level(rgb[0]) << 16 | Srgb.level(rgb[1]) << 8 | Srgb.level(rgb[2]);
            }
        return new RgbaImage(width, height, out);
    }

    /** Pixel (x, y)'s linear sRGB into {@code rgb}, unclamped and unrounded (for measuring); ks and scratch are work space. */
    void linear(int x, int y, float[] ks, double[] scratch, double[] rgb) {
        short[] row = rows[y];
        for (int i = 0; i < BANDS; i++) ks[i] = UnsignedHalf.decode(row[x * STRIDE + i]);
        KubelkaMunk.rgb(ks, 0, scratch, rgb);
    }

    /** SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014). */
    private long nextRandom() {
        long z = randomState += 0x9E3779B97F4A7C15L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    private short[] paint(int rgb) {
        short[] codes = paints.get(rgb);
        if (codes != null) return codes;
        if (paints.size() >= maxPaints) paints.clear();
        codes = fit(rgb);
        paints.put(rgb, codes);
        return codes;
    }

    private static short[] fit(int rgb) {
        KubelkaMunk.Paint paint = KubelkaMunk.paint(
                Srgb.linear((rgb >>> 16) & 0xFF), Srgb.linear((rgb >>> 8) & 0xFF), Srgb.linear(rgb & 0xFF));
        short[] codes = new short[STRIDE];
        for (int i = 0; i < STRIDE; i++) codes[i] = UnsignedHalf.encode(i < BANDS ? paint.ks()[i] : paint.scattering());
        return codes;
    }
}
