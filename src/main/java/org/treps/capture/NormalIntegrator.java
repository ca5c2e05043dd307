package org.treps.capture;

import java.util.stream.IntStream;
import org.treps.model.NormalMap;

/**
 * Heights from a normal field: the least-squares surface whose pixel-to-pixel differences best match the
 * normals' slopes, with a free (Neumann) boundary, solved exactly by a 2-D DCT (Simchony, Chellappa and
 * Shao, 1990). This is Frankot–Chellappa's Fourier solve over mirrored borders without building the 4x larger
 * mirrored image: the DCT is the Fourier transform of the mirrored field. Every scale is kept; the mean height
 * is zero. Heights are in pixels (a slope of 1 rises one pixel a pixel).
 */
public final class NormalIntegrator {
    /** Slopes are capped here (76°): a near-horizontal normal, a fit's failure, would otherwise throw a spike. */
    static final double MAX_SLOPE = 4;

    private static final int STRIP = 16;

    private NormalIntegrator() {}

    /**
     * @param normals camera frame, +y up the image; not modified
     * @param weight  per pixel, 0 where the normal is unknown (its slopes are taken as flat), or null for all known
     * @return heights in pixels, row-major, zero mean
     */
    public static double[] integrate(NormalMap normals, float[] weight) {
        int w = normals.width(), h = normals.height();
        float[] n = normals.data();
        // slopes along the image's x (right) and its rows (down): dz/dx = -nx/nz, dz/drow = +ny/nz (y is up)
        double[] p = new double[w * h], q = new double[w * h];
        IntStream.range(0, h).parallel().forEach(y -> {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                if (weight != null && !(weight[i] > 0)) continue;
                double nz = Math.max(n[3 * i + 2], 1e-6);
                p[i] = clamp(-n[3 * i] / nz);
                q[i] = clamp(n[3 * i + 1] / nz);
            }
        });
        return integrate(p, q, w, h);
    }

    /**
     * The least-squares heights for slopes {@code p} (along x) and {@code q} (along rows) at the pixel centres;
     * each difference z[x+1]-z[x] is matched to the mean of its two pixels' slopes. The arrays are not modified.
     */
    static double[] integrate(double[] p, double[] q, int w, int h) {
        // the normal equations: the grid's Laplacian (Neumann) of z equals the divergence of the edge slopes
        double[] f = new double[w * h];
        IntStream.range(0, h).parallel().forEach(y -> {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                double v = 0;
                if (x + 1 < w) v -= 0.5 * (p[i] + p[i + 1]);
                if (x > 0) v += 0.5 * (p[i] + p[i - 1]);
                if (y + 1 < h) v -= 0.5 * (q[i] + q[i + w]);
                if (y > 0) v += 0.5 * (q[i] + q[i - w]);
                f[i] = v;
            }
        });
        dct2(f, w, h, false);
        double[] cx = new double[w], cy = new double[h];
        for (int k = 0; k < w; k++) cx[k] = 2 - 2 * Math.cos(Math.PI * k / w);
        for (int k = 0; k < h; k++) cy[k] = 2 - 2 * Math.cos(Math.PI * k / h);
        IntStream.range(0, h).parallel().forEach(ky -> {
            for (int kx = 0; kx < w; kx++) {
                double d = cx[kx] + cy[ky];
                int i = ky * w + kx;
                f[i] = d == 0 ? 0 : f[i] / d;   // the mean is free: zero
            }
        });
        dct2(f, w, h, true);
        return f;
    }

    private static double clamp(double s) {
        return Math.max(-MAX_SLOPE, Math.min(MAX_SLOPE, s));
    }

    /**
     * A separable 2-D DCT-II (or its inverse) in place: rows, then columns, two at a time through one complex FFT
     * ({@link Dct#forward(double[], double[])}), each thread with its own tables.
     */
    static void dct2(double[] a, int w, int h, boolean inverse) {
        int threads = Math.max(1, Math.min(Runtime.getRuntime().availableProcessors(), 16));
        int pairs = (h + 1) / 2;
        IntStream.range(0, threads).parallel().forEach(t -> {
            Dct d = new Dct(w);
            double[] row = new double[w], other = new double[w];
            for (int p = t; p < pairs; p += threads) {
                int y = 2 * p;
                System.arraycopy(a, y * w, row, 0, w);
                if (y + 1 < h) {
                    System.arraycopy(a, (y + 1) * w, other, 0, w);
                    if (inverse) d.inverse(row, other); else d.forward(row, other);
                    System.arraycopy(other, 0, a, (y + 1) * w, w);
                } else if (inverse) {
                    d.inverse(row);
                } else {
                    d.forward(row);
                }
                System.arraycopy(row, 0, a, y * w, w);
            }
        });
        // columns in strips of STRIP: each row of a strip is one cache line or two, not one line a column
        int strips = (w + STRIP - 1) / STRIP;
        IntStream.range(0, threads).parallel().forEach(t -> {
            Dct d = new Dct(h);
            double[][] cols = new double[STRIP][h];
            for (int s = t; s < strips; s += threads) columns(a, w, h, s * STRIP, Math.min(STRIP, w - s * STRIP), cols, d, inverse);
        });
    }

    /** The columns x0 .. x0 + n - 1 of {@code a} through {@code d}, by way of {@code cols}. */
    private static void columns(double[] a, int w, int h, int x0, int n, double[][] cols, Dct d, boolean inverse) {
        for (int y = 0; y < h; y++) {
            int o = y * w + x0;
            for (int j = 0; j < n; j++) cols[j][y] = a[o + j];
        }
        for (int j = 0; j < n; j += 2) {
            if (j + 1 < n) {
                if (inverse) d.inverse(cols[j], cols[j + 1]); else d.forward(cols[j], cols[j + 1]);
            } else if (inverse) {
                d.inverse(cols[j]);
            } else {
                d.forward(cols[j]);
            }
        }
        for (int y = 0; y < h; y++) {
            int o = y * w + x0;
            for (int j = 0; j < n; j++) a[o + j] = cols[j][y];
        }
    }
}
