package org.treps.capture;

/**
 * The DCT-II and its inverse of one length through one complex FFT of the same length (Makhoul, 1980):
 * the even samples forward, the odd ones backward, then a quarter-sample twiddle. Unnormalised:
 * {@code X[k] = sum x[n] cos(pi k (2n+1) / 2N)}; {@link #inverse} undoes {@link #forward} exactly.
 * Not thread-safe; one a thread.
 */
final class Dct {
    private final int n;
    private final Fft fft;
    private final double[] re, im, twRe, twIm;

    Dct(int n) {
        this.n = n;
        fft = new Fft(n);
        re = new double[n];
        im = new double[n];
        twRe = new double[n];
        twIm = new double[n];
        for (int k = 0; k < n; k++) {
            twRe[k] = Math.cos(Math.PI * k / (2.0 * n));
            twIm[k] = -Math.sin(Math.PI * k / (2.0 * n));
        }
    }

    /** {@code x} (length n) is replaced by its DCT-II. */
    void forward(double[] x) {
        for (int i = 0; i < (n + 1) / 2; i++) re[i] = x[2 * i];
        for (int i = 0; i < n / 2; i++) re[n - 1 - i] = x[2 * i + 1];
        java.util.Arrays.fill(im, 0);
        fft.transform(re, im, false);
        for (int k = 0; k < n; k++) x[k] = re[k] * twRe[k] - im[k] * twIm[k];
    }

    /** {@code x} (length n), a DCT-II, is replaced by the samples it came from. */
    void inverse(double[] x) {
        // V[k] = e^{i pi k / 2N} (X[k] - i X[N-k]), X[N] = 0; v = ifft(V); the samples unshuffle from v
        for (int k = 0; k < n; k++) {
            double a = x[k], b = k == 0 ? 0 : -x[n - k];
            double cr = twRe[k], ci = -twIm[k];
            re[k] = a * cr - b * ci;
            im[k] = a * ci + b * cr;
        }
        fft.transform(re, im, true);
        for (int i = 0; i < (n + 1) / 2; i++) x[2 * i] = re[i];
        for (int i = 0; i < n / 2; i++) x[2 * i + 1] = re[n - 1 - i];
    }

    /**
     * {@code x} and {@code y} (length n each) are replaced by their DCT-IIs through one complex FFT: a real sequence's
     * transform is Hermitian, so x as the real part and y as the imaginary part come apart again from Z[k] and Z[n-k].
     * Half the work of two {@link #forward} calls, and the same result to rounding.
     */
    void forward(double[] x, double[] y) {
        for (int i = 0; i < (n + 1) / 2; i++) { re[i] = x[2 * i]; im[i] = y[2 * i]; }
        for (int i = 0; i < n / 2; i++) { re[n - 1 - i] = x[2 * i + 1]; im[n - 1 - i] = y[2 * i + 1]; }
        fft.transform(re, im, false);
        for (int k = 0; k < n; k++) {
            int m = k == 0 ? 0 : n - k;
            double zr = re[k], zi = im[k], mr = re[m], mi = im[m];
            double ar = 0.5 * (zr + mr), ai = 0.5 * (zi - mi);   // x's transform at k
            double br = 0.5 * (zi + mi), bi = 0.5 * (mr - zr);   // y's
            x[k] = ar * twRe[k] - ai * twIm[k];
            y[k] = br * twRe[k] - bi * twIm[k];
        }
    }

    /** {@code x} and {@code y}, DCT-IIs, are replaced by the samples they came from, through one complex inverse FFT. */
    void inverse(double[] x, double[] y) {
        for (int k = 0; k < n; k++) {
            double cr = twRe[k], ci = -twIm[k];
            double a = x[k], b = k == 0 ? 0 : -x[n - k];
            double c = y[k], d = k == 0 ? 0 : -y[n - k];
            // V_x + i V_y, each V = e^{i pi k / 2N} (X[k] - i X[N-k])
            double vxr = a * cr - b * ci, vxi = a * ci + b * cr;
            double vyr = c * cr - d * ci, vyi = c * ci + d * cr;
            re[k] = vxr - vyi;
            im[k] = vxi + vyr;
        }
        fft.transform(re, im, true);
        for (int i = 0; i < (n + 1) / 2; i++) { x[2 * i] = re[i]; y[2 * i] = im[i]; }
        for (int i = 0; i < n / 2; i++) { x[2 * i + 1] = re[n - 1 - i]; y[2 * i + 1] = im[n - 1 - i]; }
    }
}
