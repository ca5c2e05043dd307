package org.treps.compose.colour;

import java.util.HashMap;
import java.util.Map;
import org.treps.model.RgbaImage;

/**
 * The straightforward Kubelka-Munk canvas, as {@code KmCanvas} was before its storage went to 16 bits: 17 floats a
 * pixel (the K/S spectrum and the scattering) in one array, mixed in float. The reference that {@link KmCanvas}'s
 * colours are measured against ({@code KmCanvasTest}, {@code org.treps.bench.compose.KmStorageError}).
 *
 * <p>{@link ColourMix#KM}: the canvas holds, per pixel, the paint's K/S spectrum ({@link Spectra#BANDS}
 * floats) and its scattering. A stroke pixel of coverage a is new paint at concentration a: by Duncan's
 * rule the K/S spectrum moves towards the stroke's by {@link KubelkaMunk#weight} and the scattering
 * becomes {@code a s_new + (1 - a) s_old}. Paints are fitted once per colour and kept: a painting has a
 * few thousand colours, not millions.
 */
public final class FloatKmCanvas implements ColourCanvas {
    private static final int BANDS = Spectra.BANDS;
    private final int width, height;
    private final float[] ks;
    private final float[] scattering;
    private final Map<Integer, KubelkaMunk.Paint> paints = new HashMap<>();

    public FloatKmCanvas(int width, int height, int groundRgb) {
        this.width = width;
        this.height = height;
        int n = width * height;
        ks = new float[Math.multiplyExact(n, BANDS)];
        scattering = new float[n];
        KubelkaMunk.Paint ground = paint(groundRgb);
        for (int i = 0; i < n; i++) System.arraycopy(ground.ks(), 0, ks, i * BANDS, BANDS);
        java.util.Arrays.fill(scattering, ground.scattering());
    }

    @Override public void paint(RgbaImage stroke, int x, int y) {
        int sw = stroke.width();
        int[] px = stroke.pixels();
        int x0 = Math.max(0, -x), x1 = Math.min(sw, width - x);
        int y0 = Math.max(0, -y), y1 = Math.min(stroke.height(), height - y);
        int lastRgb = -1;
        float[] paint = null;
        float s = 0;
        for (int row = y0; row < y1; row++) {
            int src = row * sw, dst = (y + row) * width + x;
            for (int col = x0; col < x1; col++) {
                int p = px[src + col];
                int alpha = p >>> 24;
                if (alpha == 0) continue;
                int rgb = p & 0xFFFFFF;
                if (rgb != lastRgb) {
                    KubelkaMunk.Paint found = paint(rgb);
                    paint = found.ks();
                    s = found.scattering();
                    lastRgb = rgb;
                }
                int d = dst + col, k = d * BANDS;
                if (alpha == 255) {
                    System.arraycopy(paint, 0, ks, k, BANDS);
                    scattering[d] = s;
                    continue;
                }
                float c = alpha / 255f, old = scattering[d];
                float w = KubelkaMunk.weight(c, s, old), keep = 1 - w;
                for (int i = 0; i < BANDS; i++) ks[k + i] = ks[k + i] * keep + paint[i] * w;
                scattering[d] = c * s + (1 - c) * old;
            }
        }
    }

    @Override public RgbaImage image() {
        int[] out = new int[width * height];
        double[] scratch = new double[BANDS], rgb = new double[3];
        for (int i = 0; i < out.length; i++) {
            KubelkaMunk.rgb(ks, i * BANDS, scratch, rgb);
            out[i] = 0xFF000000 | Srgb.level(rgb[0]) << 16 | Srgb.level(rgb[1]) << 8 | Srgb.level(rgb[2]);
        }
        return new RgbaImage(width, height, out);
    }

    /** Linear sRGB of pixel (x, y) of {@code canvas}, a {@link FloatKmCanvas} or the product's km canvas, before clamping and rounding. */
    public static double[] linear(ColourCanvas canvas, int x, int y) {
        double[] rgb = new double[3], scratch = new double[BANDS];
        if (canvas instanceof FloatKmCanvas f) KubelkaMunk.rgb(f.ks, (y * f.width + x) * BANDS, scratch, rgb);
        else ((KmCanvas) canvas).linear(x, y, new float[BANDS], scratch, rgb);
        return rgb;
    }

    private KubelkaMunk.Paint paint(int rgb) {
        return paints.computeIfAbsent(rgb, c -> KubelkaMunk.paint(
                Srgb.linear((c >>> 16) & 0xFF), Srgb.linear((c >>> 8) & 0xFF), Srgb.linear(c & 0xFF)));
    }
}
