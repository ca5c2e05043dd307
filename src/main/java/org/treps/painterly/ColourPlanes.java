package org.treps.painterly;

import org.treps.model.RgbaImage;

/**
 * A colour image as three float planes (0..255, row-major), the form the painter computes on.
 * Plain arrays keep the per-pixel loops free of getRGB calls and boxing.
 */
final class ColourPlanes {
    final int width;
    final int height;
    final float[] r;
    final float[] g;
    final float[] b;

    ColourPlanes(int width, int height) {
        this.width = width;
        this.height = height;
        int n = width * height;
        r = new float[n];
        g = new float[n];
        b = new float[n];
    }

    /** The colour channels of {@code image}; alpha is ignored (a photo is opaque). Not modified. */
    static ColourPlanes of(RgbaImage image) {
        ColourPlanes p = new ColourPlanes(image.width(), image.height());
        int[] px = image.pixels();
        for (int i = 0; i < px.length; i++) {
            p.r[i] = (px[i] >>> 16) & 0xFF;
            p.g[i] = (px[i] >>> 8) & 0xFF;
            p.b[i] = px[i] & 0xFF;
        }
        return p;
    }

    /** An opaque image, each channel rounded to the nearest level. */
    RgbaImage toRgba() {
        int[] out = new int[width * height];
        for (int i = 0; i < out.length; i++)
            out[i] = 0xFF000000 | level(r[i]) << 16 | level(g[i]) << 8 | level(b[i]);
        return new RgbaImage(width, height, out);
    }

    static int level(float v) {
        int l = Math.round(v);
        return l < 0 ? 0 : Math.min(l, 255);
    }

    /** Rec. 601 luma of every pixel. */
    float[] luminance() {
        float[] y = new float[r.length];
        for (int i = 0; i < y.length; i++) y[i] = 0.299f * r[i] + 0.587f * g[i] + 0.114f * b[i];
        return y;
    }

    /** Mean of each channel, as {r, g, b}. */
    float[] mean() {
        double sr = 0, sg = 0, sb = 0;
        for (int i = 0; i < r.length; i++) {
            sr += r[i];
            sg += g[i];
            sb += b[i];
        }
        int n = r.length;
        return new float[] {(float) (sr / n), (float) (sg / n), (float) (sb / n)};
    }

    /**
     * A Gaussian blur of standard deviation {@code sigma} approximated by three box blurs (error under 3%),
     * so the cost does not grow with the brush size. Edges are clamped. This image is not modified.
     */
    ColourPlanes blurred(double sigma) {
        ColourPlanes out = new ColourPlanes(width, height);
        float[][] src = {r, g, b};
        float[][] dst = {out.r, out.g, out.b};
        int[] boxes = boxRadii(sigma);
        float[] tmp = new float[r.length];
        for (int c = 0; c < 3; c++) {
            System.arraycopy(src[c], 0, dst[c], 0, r.length);
            for (int radius : boxes) {
                if (radius == 0) continue;
                boxRows(dst[c], tmp, radius);
                boxColumns(tmp, dst[c], radius);
            }
        }
        return out;
    }

    /** Radii of three boxes whose repeated application has variance sigma^2 (Wells 1986, Kovesi 2010). */
    static int[] boxRadii(double sigma) {
        if (!(sigma > 0.3)) return new int[] {0, 0, 0};
        int n = 3;
        double ideal = Math.sqrt(12 * sigma * sigma / n + 1);
        int lower = (int) Math.floor(ideal);
        if (lower % 2 == 0) lower--;
        int upper = lower + 2;
        double m = (12 * sigma * sigma - n * lower * lower - 4.0 * n * lower - 3.0 * n) / (-4.0 * lower - 4);
        long smaller = Math.round(m);
        int[] radii = new int[n];
        for (int i = 0; i < n; i++) radii[i] = ((i < smaller ? lower : upper) - 1) / 2;
        return radii;
    }

    private void boxRows(float[] src, float[] dst, int radius) {
        float scale = 1f / (2 * radius + 1);
        for (int y = 0; y < height; y++) {
            int row = y * width;
            double sum = 0;
            for (int k = -radius; k <= radius; k++) sum += src[row + clamp(k, width)];
            for (int x = 0; x < width; x++) {
                dst[row + x] = (float) (sum * scale);
                sum += src[row + clamp(x + radius + 1, width)] - src[row + clamp(x - radius, width)];
            }
        }
    }

    private void boxColumns(float[] src, float[] dst, int radius) {
        float scale = 1f / (2 * radius + 1);
        double[] sum = new double[width];
        for (int k = -radius; k <= radius; k++) {
            int row = clamp(k, height) * width;
            for (int x = 0; x < width; x++) sum[x] += src[row + x];
        }
        for (int y = 0; y < height; y++) {
            int row = y * width;
            int add = clamp(y + radius + 1, height) * width;
            int sub = clamp(y - radius, height) * width;
            for (int x = 0; x < width; x++) {
                dst[row + x] = (float) (sum[x] * scale);
                sum[x] += src[add + x] - src[sub + x];
            }
        }
    }

    private static int clamp(int i, int n) {
        return i < 0 ? 0 : i >= n ? n - 1 : i;
    }

    /**
     * This image resampled to {@code w x h} with a tent filter widened by the scale factor when shrinking,
     * so downscaling averages every source pixel and upscaling interpolates bilinearly.
     */
    ColourPlanes resized(int w, int h) {
        if (w == width && h == height) return this;
        float[][] src = {r, g, b};
        ColourPlanes out = new ColourPlanes(w, h);
        float[][] dst = {out.r, out.g, out.b};
        Resampler across = new Resampler(width, w);
        Resampler down = new Resampler(height, h);
        float[] tmp = new float[w * height];
        for (int c = 0; c < 3; c++) {
            for (int y = 0; y < height; y++) across.apply(src[c], y * width, 1, tmp, y * w, 1);
            for (int x = 0; x < w; x++) down.apply(tmp, x, w, dst[c], x, w);
        }
        return out;
    }

    /** Precomputed tent-filter weights mapping n source samples to m output samples. */
    private static final class Resampler {
        final int n;
        final int[] first;
        final float[][] weights;

        Resampler(int n, int m) {
            this.n = n;
            double scale = (double) n / m;
            double support = Math.max(1.0, scale);
            first = new int[m];
            weights = new float[m][];
            for (int o = 0; o < m; o++) {
                double centre = (o + 0.5) * scale - 0.5;
                int lo = (int) Math.ceil(centre - support);
                int hi = (int) Math.floor(centre + support);
                float[] w = new float[hi - lo + 1];
                double total = 0;
                for (int i = lo; i <= hi; i++) {
                    double t = 1 - Math.abs(i - centre) / support;
                    w[i - lo] = (float) Math.max(0, t);
                    total += w[i - lo];
                }
                for (int i = 0; i < w.length; i++) w[i] = (float) (w[i] / total);
                first[o] = lo;
                weights[o] = w;
            }
        }

        void apply(float[] src, int srcStart, int srcStride, float[] dst, int dstStart, int dstStride) {
            for (int o = 0; o < first.length; o++) {
                float[] w = weights[o];
                double sum = 0;
                for (int k = 0; k < w.length; k++) sum += w[k] * src[srcStart + clamp(first[o] + k, n) * srcStride];
                dst[dstStart + o * dstStride] = (float) sum;
            }
        }
    }
}
