package org.treps.compose.colour;

import org.treps.model.RgbaImage;

/**
 * {@link ColourMix#ALPHA}: each channel is {@code under * (1 - a) + stroke * a} on sRGB levels in float,
 * the very arithmetic of the painterly renderer's canvas, so a sample painted on the same ground comes
 * back level for level.
 */
final class AlphaCanvas implements ColourCanvas {
    private final int width, height;
    private final float[] r, g, b;

    AlphaCanvas(int width, int height, int groundRgb) {
        this.width = width;
        this.height = height;
        int n = width * height;
        r = new float[n];
        g = new float[n];
        b = new float[n];
        java.util.Arrays.fill(r, (groundRgb >>> 16) & 0xFF);
        java.util.Arrays.fill(g, (groundRgb >>> 8) & 0xFF);
        java.util.Arrays.fill(b, groundRgb & 0xFF);
    }

    @Override public void paint(RgbaImage stroke, int x, int y) {
        int sw = stroke.width();
        int[] px = stroke.pixels();
        int x0 = Math.max(0, -x), x1 = Math.min(sw, width - x);
        int y0 = Math.max(0, -y), y1 = Math.min(stroke.height(), height - y);
        for (int row = y0; row < y1; row++) {
            int src = row * sw, dst = (y + row) * width + x;
            for (int col = x0; col < x1; col++) {
                int p = px[src + col];
                int alpha = p >>> 24;
                if (alpha == 0) continue;
                float a = alpha / 255f, keep = 1 - a;
                int k = dst + col;
                r[k] = r[k] * keep + ((p >>> 16) & 0xFF) * a;
                g[k] = g[k] * keep + ((p >>> 8) & 0xFF) * a;
                b[k] = b[k] * keep + (p & 0xFF) * a;
            }
        }
    }

    @Override public RgbaImage image() {
        int[] out = new int[r.length];
        for (int i = 0; i < out.length; i++) out[i] = 0xFF000000 | level(r[i]) << 16 | level(g[i]) << 8 | level(b[i]);
        return new RgbaImage(width, height, out);
    }

    private static int level(float v) {
        int l = Math.round(v);
        return l < 0 ? 0 : Math.min(l, 255);
    }
}
