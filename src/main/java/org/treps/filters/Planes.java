package org.treps.filters;

/**
 * Row-major float-plane kernels shared by the filters: separable convolution and 3x3 gradients.
 * Every method reads {@code src} only and returns a new array.
 */
final class Planes {
    private Planes() {}

    /** Normalised Gaussian weights for {@code sigma}, radius ceil(3 sigma). */
    static float[] gaussian(double sigma) {
        int r = Math.max(1, (int) Math.ceil(3 * sigma));
        float[] k = new float[2 * r + 1];
        double sum = 0;
        double[] w = new double[k.length];
        for (int i = -r; i <= r; i++) {
            w[i + r] = Math.exp(-(double) i * i / (2 * sigma * sigma));
            sum += w[i + r];
        }
        for (int i = 0; i < k.length; i++) k[i] = (float) (w[i] / sum);
        return k;
    }

    static float[] box(int radius) {
        float[] k = new float[2 * radius + 1];
        java.util.Arrays.fill(k, 1f / k.length);
        return k;
    }

    /** Convolves rows then columns with the same odd-length symmetric kernel. */
    static float[] separable(float[] src, int w, int h, float[] kernel, Edges edges) {
        return columns(rows(src, w, h, kernel, edges), w, h, kernel, edges);
    }

    static float[] rows(float[] src, int w, int h, float[] k, Edges edges) {
        int r = k.length / 2;
        float[] out = new float[src.length];
        // each row is copied once into a buffer extended by r border pixels, so the taps never branch
        float[] row = new float[w + 2 * r];
        for (int y = 0; y < h; y++) {
            int base = y * w;
            for (int i = 0; i < r; i++) {
                row[i] = src[base + edges.index(i - r, w)];
                row[r + w + i] = src[base + edges.index(w + i, w)];
            }
            System.arraycopy(src, base, row, r, w);
            // tap by tap over the whole row: the same sums in the same order as a per-pixel loop, but the
            // inner loop streams and vectorises
            for (int i = 0; i < k.length; i++) {
                float ki = k[i];
                for (int x = 0; x < w; x++) out[base + x] += ki * row[x + i];
            }
        }
        return out;
    }

    static float[] columns(float[] src, int w, int h, float[] k, Edges edges) {
        int r = k.length / 2;
        float[] out = new float[src.length];
        for (int y = 0; y < h; y++) {
            int row = y * w;
            boolean inside = y >= r && y + r < h;
            for (int i = 0; i < k.length; i++) {
                int sy = inside ? y - r + i : edges.index(y - r + i, h);
                float ki = k[i];
                int srow = sy * w;
                // accumulate whole rows: streams memory instead of striding down columns
                for (int x = 0; x < w; x++) out[row + x] += ki * src[srow + x];
            }
        }
        return out;
    }

    /**
     * Gradient of a 3x3 operator of the Sobel family: Gx = [1 c 1]^T (smoothing down) times
     * [-1 0 1] (difference across), Gy its transpose with +y pointing down the rows.
     * Writes Gx and Gy into {@code gx}, {@code gy}.
     */
    static void gradient3(float[] src, int w, int h, float c, Edges edges, float[] gx, float[] gy) {
        for (int y = 0; y < h; y++) {
            int up = edges.index(y - 1, h) * w;
            int mid = y * w;
            int down = edges.index(y + 1, h) * w;
            gradientAt(src, w, c, up, mid, down, 0, edges.index(-1, w), edges.index(1, w), gx, gy);
            // interior: neighbours are plain offsets, no border lookups
            for (int x = 1; x < w - 1; x++) gradientAt(src, w, c, up, mid, down, x, x - 1, x + 1, gx, gy);
            if (w > 1) gradientAt(src, w, c, up, mid, down, w - 1, w - 2, edges.index(w, w), gx, gy);
        }
    }

    private static void gradientAt(float[] src, int w, float c, int up, int mid, int down, int x, int l, int r, float[] gx, float[] gy) {
        float tl = src[up + l], t = src[up + x], tr = src[up + r];
        float ml = src[mid + l], mr = src[mid + r];
        float bl = src[down + l], b = src[down + x], br = src[down + r];
        gx[mid + x] = (tr + c * mr + br) - (tl + c * ml + bl);
        gy[mid + x] = (bl + c * b + br) - (tl + c * t + tr);
    }

    /** Roberts cross: Gx = p(x,y) - p(x+1,y+1), Gy = p(x+1,y) - p(x,y+1). */
    static void roberts(float[] src, int w, int h, Edges edges, float[] gx, float[] gy) {
        for (int y = 0; y < h; y++) {
            int mid = y * w;
            int down = edges.index(y + 1, h) * w;
            for (int x = 0; x < w; x++) {
                int r = edges.index(x + 1, w);
                gx[mid + x] = src[mid + x] - src[down + r];
                gy[mid + x] = src[mid + r] - src[down + x];
            }
        }
    }

    /** Divides by the largest value (negatives become 0); an all-zero plane stays zero. */
    static float[] normaliseByMax(float[] a) {
        float max = 0;
        for (float v : a) if (v > max) max = v;
        float[] out = new float[a.length];
        if (max <= 0) return out;
        float inv = 1f / max;
        for (int i = 0; i < a.length; i++) out[i] = a[i] > 0 ? Math.min(1f, a[i] * inv) : 0f;
        return out;
    }

    static float clamp01(float v) {
        return v < 0 ? 0 : (v > 1 ? 1 : v);
    }
}
