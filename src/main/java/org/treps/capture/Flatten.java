package org.treps.capture;

/**
 * What is taken out of an integrated height field before it is normalised. Photometric stereo's small biases
 * (a light a little off its recorded direction, a lamp nearer than infinity, inter-reflection) add up over a
 * large canvas into a tilt and a bowl far larger than the paint's own relief; integration cannot tell them
 * from a real warp of the canvas, so they are fitted by least squares and subtracted (docs/capture.md).
 */
public enum Flatten {
    /** Keep every scale, tilt included. */
    NONE(0),
    /** Subtract the best-fit plane: the tilt of the canvas against the camera (the default). */
    PLANE(3),
    /** Subtract the best-fit quadratic surface: tilt and the bowl that a near lamp gives. */
    QUADRATIC(6);

    private final int terms;

    Flatten(int terms) { this.terms = terms; }

    /**
     * Subtracts the least-squares fit of this kind from {@code z} in place.
     *
     * @param weight per pixel (0 leaves a pixel out of the fit, it is still corrected), or null for all equal
     */
    public void apply(double[] z, int w, int h, float[] weight) {
        if (terms == 0) return;
        // the normal equations summed in bands of rows on every core, then the bands in order: the same sums every run
        int bands = Math.max(1, Math.min(h, 64));
        double[][] partial = new double[bands][];
        java.util.stream.IntStream.range(0, bands).parallel().forEach(band -> {
            double[] sums = new double[terms * terms + terms];
            double[] f = new double[terms];
            for (int y = band * h / bands; y < (band + 1) * h / bands; y++) {
                for (int x = 0; x < w; x++) {
                    int i = y * w + x;
                    double wt = weight == null ? 1 : weight[i];
                    if (!(wt > 0)) continue;
                    basis(x, y, w, h, f);
                    for (int r = 0; r < terms; r++) {
                        sums[terms * terms + r] += wt * f[r] * z[i];
                        for (int c = 0; c < terms; c++) sums[r * terms + c] += wt * f[r] * f[c];
                    }
                }
            }
            partial[band] = sums;
        });
        double[][] a = new double[terms][terms];
        double[] b = new double[terms];
        for (double[] sums : partial) {
            for (int r = 0; r < terms; r++) {
                b[r] += sums[terms * terms + r];
                for (int c = 0; c < terms; c++) a[r][c] += sums[r * terms + c];
            }
        }
        double[] coef = solve(a, b);
        if (coef == null) return;   // too few weighted pixels to fit: leave the field as it is
        java.util.stream.IntStream.range(0, h).parallel().forEach(y -> {
            double[] f = new double[terms];
            for (int x = 0; x < w; x++) {
                basis(x, y, w, h, f);
                double v = 0;
                for (int r = 0; r < terms; r++) v += coef[r] * f[r];
                z[y * w + x] -= v;
            }
        });
    }

    /** 1, u, v (, u², uv, v²) in coordinates scaled to -1..1, so the normal equations stay well conditioned. */
    private void basis(int x, int y, int w, int h, double[] f) {
        double u = w > 1 ? 2.0 * x / (w - 1) - 1 : 0, v = h > 1 ? 2.0 * y / (h - 1) - 1 : 0;
        f[0] = 1;
        f[1] = u;
        f[2] = v;
        if (terms > 3) {
            f[3] = u * u;
            f[4] = u * v;
            f[5] = v * v;
        }
    }

    /** Gaussian elimination with partial pivoting; null when singular. */
    static double[] solve(double[][] a, double[] b) {
        int n = b.length;
        double[][] m = new double[n][];
        for (int i = 0; i < n; i++) m[i] = a[i].clone();
        double[] r = b.clone();
        for (int c = 0; c < n; c++) {
            int piv = c;
            for (int i = c + 1; i < n; i++) if (Math.abs(m[i][c]) > Math.abs(m[piv][c])) piv = i;
            if (Math.abs(m[piv][c]) < 1e-12) return null;
            double[] t = m[c]; m[c] = m[piv]; m[piv] = t;
            double s = r[c]; r[c] = r[piv]; r[piv] = s;
            for (int i = c + 1; i < n; i++) {
                double k = m[i][c] / m[c][c];
                for (int j = c; j < n; j++) m[i][j] -= k * m[c][j];
                r[i] -= k * r[c];
            }
        }
        double[] x = new double[n];
        for (int i = n - 1; i >= 0; i--) {
            double s = r[i];
            for (int j = i + 1; j < n; j++) s -= m[i][j] * x[j];
            x[i] = s / m[i][i];
        }
        return x;
    }
}
