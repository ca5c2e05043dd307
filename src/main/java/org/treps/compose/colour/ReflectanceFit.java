package org.treps.compose.colour;

/**
 * The smoothest reflectance spectrum of a linear sRGB colour, by Burns' LHTSS method ("least hyperbolic
 * tangent slope squared", S. A. Burns, "Numerical methods for smoothest reflectance reconstruction",
 * Color Research and Application 45(1), 2020). The spectrum is written {@code R = (tanh z + 1) / 2}, so it
 * lies strictly between 0 and 1 as Kubelka-Munk needs, and {@code z} minimises the summed squared
 * differences between neighbouring bands subject to the spectrum having exactly the colour asked for.
 * Newton's method on the Lagrange conditions converges in a handful of steps.
 *
 * <p>Burns chose smoothness because real paints have smooth, broad spectra; the tanh form keeps a
 * yellow's and a blue's spectra overlapping in the green, which is why they mix to green (his
 * "Subtractive color mixture computation", arXiv:1710.06364, shows the same).
 */
public final class ReflectanceFit {
    /** Targets are kept this far inside 0..1: black and white would need an infinite z. */
    static final double MARGIN = 1e-4;
    private static final int N = Spectra.BANDS;
    private static final int ITERATIONS = 100;
    private static final double TOLERANCE = 1e-12;
    /** Twice the second-difference matrix D1'D1 of the smoothness term, tridiagonal. */
    private static final double[][] SMOOTH = smoothness();

    private ReflectanceFit() {}

    /** The reflectance (Spectra.BANDS values, each in (0, 1)) whose linear sRGB is (r, g, b), each clamped to 0..1. */
    public static double[] spectrum(double r, double g, double b) {
        double[] rgb = {clamp(r), clamp(g), clamp(b)};
        double[] z = new double[N], lambda = new double[3];
        double[] rho = new double[N], d1 = new double[N], d2 = new double[N];
        int size = N + 3;
        double[][] jac = new double[size][size];
        double[] f = new double[size];
        for (int it = 0; it < ITERATIONS; it++) {
            for (int i = 0; i < N; i++) {
                double t = Math.tanh(z[i]), sech2 = 1 - t * t;
                rho[i] = (t + 1) / 2;
                d1[i] = sech2 / 2;
                d2[i] = -sech2 * t;
            }
            // F = [SMOOTH z + diag(d1) A' lambda ; A rho - rgb]
            double norm = 0;
            for (int i = 0; i < N; i++) {
                double s = 0, atl = 0;
                for (int k = 0; k < N; k++) s += SMOOTH[i][k] * z[k];
                for (int c = 0; c < 3; c++) atl += Spectra.TO_RGB[c][i] * lambda[c];
                f[i] = s + d1[i] * atl;
                for (int k = 0; k < N; k++) jac[i][k] = SMOOTH[i][k];
                jac[i][i] += d2[i] * atl;
                for (int c = 0; c < 3; c++) {
                    jac[i][N + c] = d1[i] * Spectra.TO_RGB[c][i];
                    jac[N + c][i] = jac[i][N + c];
                }
            }
            for (int c = 0; c < 3; c++) {
                double s = 0;
                for (int i = 0; i < N; i++) s += Spectra.TO_RGB[c][i] * rho[i];
                f[N + c] = s - rgb[c];
                for (int k = 0; k < 3; k++) jac[N + c][N + k] = 0;
            }
            for (double v : f) norm += v * v;
            if (norm < TOLERANCE * TOLERANCE) break;
            double[] step = solve(jac, f);
            if (step == null) break;
            for (int i = 0; i < N; i++) z[i] -= step[i];
            for (int c = 0; c < 3; c++) lambda[c] -= step[N + c];
        }
        double[] out = new double[N];
        for (int i = 0; i < N; i++) out[i] = (Math.tanh(z[i]) + 1) / 2;
        return out;
    }

    private static double[][] smoothness() {
        double[][] m = new double[N][N];
        for (int i = 0; i + 1 < N; i++) {
            // (z[i+1] - z[i])^2 differentiated: 2 on the diagonal, -2 beside it
            m[i][i] += 2;
            m[i + 1][i + 1] += 2;
            m[i][i + 1] -= 2;
            m[i + 1][i] -= 2;
        }
        return m;
    }

    private static double clamp(double v) { return v < MARGIN ? MARGIN : Math.min(v, 1 - MARGIN); }

    /** Gaussian elimination with partial pivoting on copies; null when singular. */
    static double[] solve(double[][] a0, double[] b0) {
        int n = b0.length;
        double[][] a = new double[n][];
        for (int i = 0; i < n; i++) a[i] = a0[i].clone();
        double[] b = b0.clone();
        for (int col = 0; col < n; col++) {
            int pivot = col;
            for (int row = col + 1; row < n; row++) if (Math.abs(a[row][col]) > Math.abs(a[pivot][col])) pivot = row;
            if (Math.abs(a[pivot][col]) < 1e-300) return null;
            double[] tr = a[col]; a[col] = a[pivot]; a[pivot] = tr;
            double tb = b[col]; b[col] = b[pivot]; b[pivot] = tb;
            for (int row = col + 1; row < n; row++) {
                double k = a[row][col] / a[col][col];
                if (k == 0) continue;
                for (int c = col; c < n; c++) a[row][c] -= k * a[col][c];
                b[row] -= k * b[col];
            }
        }
        double[] x = new double[n];
        for (int row = n - 1; row >= 0; row--) {
            double s = b[row];
            for (int c = row + 1; c < n; c++) s -= a[row][c] * x[c];
            x[row] = s / a[row][row];
        }
        return x;
    }
}
