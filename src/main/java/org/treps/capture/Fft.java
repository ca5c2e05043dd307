package org.treps.capture;

/**
 * An in-place complex FFT of one length: iterative radix-2 for powers of two, Bluestein's chirp-z (a radix-2
 * convolution) for every other length, so a 1536-pixel canvas side costs no more than a 4096 one. Nothing in
 * the project's dependencies has one; this one is small and tested against the O(n²) sum. Not thread-safe:
 * each thread makes its own (the tables are cheap next to a 2-D transform).
 */
final class Fft {
    private final int n;
    private final Radix2 radix2;       // the length itself, when a power of two
    private final Radix2 conv;         // Bluestein's convolution length for lengths with a large odd factor
    private final int odd;             // n = odd * 2^p with a small odd factor: odd FFTs of 2^p and one combining pass
    private final Radix2 part;
    private final double[] twCos, twSin, partRe, partIm, subRe, subIm;
    private final int[] twIndex;
    private final double[] chirpRe, chirpIm, kernelRe, kernelIm, workRe, workIm;

    Fft(int n) {
        if (n < 1) throw new IllegalArgumentException("length must be at least 1, was " + n);
        this.n = n;
        int o = n >> Integer.numberOfTrailingZeros(n);
        if (o > 1 && o <= MAX_ODD) {
            // a canvas side such as 1536 = 3 * 512: three radix-2 transforms and a 3-point combine, not Bluestein's 4096-point pair
            odd = o;
            part = new Radix2(n / o);
            twCos = new double[n];
            twSin = new double[n];
            for (int i = 0; i < n; i++) { twCos[i] = Math.cos(2 * Math.PI * i / n); twSin[i] = -Math.sin(2 * Math.PI * i / n); }
            partRe = new double[n];
            partIm = new double[n];
            subRe = new double[n / o];
            subIm = new double[n / o];
            twIndex = new int[o];
            radix2 = conv = null;
            chirpRe = chirpIm = kernelRe = kernelIm = workRe = workIm = null;
            return;
        }
        odd = 1;
        part = null;
        twCos = twSin = partRe = partIm = subRe = subIm = null;
        twIndex = null;
        if (Integer.bitCount(n) == 1) {
            radix2 = new Radix2(n);
            conv = null;
            chirpRe = chirpIm = kernelRe = kernelIm = workRe = workIm = null;
            return;
        }
        radix2 = null;
        int m = Integer.highestOneBit(2 * n - 1) << 1;
        conv = new Radix2(m);
        chirpRe = new double[n];
        chirpIm = new double[n];
        for (int k = 0; k < n; k++) {
            // k² mod 2n keeps the angle exact for large k
            double a = Math.PI * ((long) k * k % (2L * n)) / n;
            chirpRe[k] = Math.cos(a);
            chirpIm[k] = -Math.sin(a);
        }
        kernelRe = new double[m];
        kernelIm = new double[m];
        kernelRe[0] = chirpRe[0];
        kernelIm[0] = -chirpIm[0];
        for (int k = 1; k < n; k++) {
            kernelRe[k] = kernelRe[m - k] = chirpRe[k];
            kernelIm[k] = kernelIm[m - k] = -chirpIm[k];
        }
        conv.transform(kernelRe, kernelIm, false);
        workRe = new double[m];
        workIm = new double[m];
    }

    int length() { return n; }

    /** Transforms {@code re, im} (length n) in place; the inverse includes the 1/n. */
    void transform(double[] re, double[] im, boolean inverse) {
        if (inverse) {   // ifft(x) = conj(fft(conj(x))) / n
            for (int i = 0; i < n; i++) im[i] = -im[i];
            forward(re, im);
            double s = 1.0 / n;
            for (int i = 0; i < n; i++) {
                re[i] *= s;
                im[i] = -im[i] * s;
            }
        } else {
            forward(re, im);
        }
    }

    /** The largest odd factor split off directly: the combining pass costs odd operations a sample. */
    static final int MAX_ODD = 15;

    private void forward(double[] re, double[] im) {
        if (radix2 != null) {
            radix2.transform(re, im, false);
            return;
        }
        if (part != null) {
            split(re, im);
            return;
        }
        int m = workRe.length;
        java.util.Arrays.fill(workRe, 0);
        java.util.Arrays.fill(workIm, 0);
        for (int k = 0; k < n; k++) {
            workRe[k] = re[k] * chirpRe[k] - im[k] * chirpIm[k];
            workIm[k] = re[k] * chirpIm[k] + im[k] * chirpRe[k];
        }
        conv.transform(workRe, workIm, false);
        for (int k = 0; k < m; k++) {
            double r = workRe[k] * kernelRe[k] - workIm[k] * kernelIm[k];
            double i = workRe[k] * kernelIm[k] + workIm[k] * kernelRe[k];
            workRe[k] = r;
            workIm[k] = -i;                 // conjugate for the inverse through the forward transform
        }
        conv.transform(workRe, workIm, false);
        double s = 1.0 / m;
        for (int k = 0; k < n; k++) {
            double r = workRe[k] * s, i = -workIm[k] * s;
            re[k] = r * chirpRe[k] - i * chirpIm[k];
            im[k] = r * chirpIm[k] + i * chirpRe[k];
        }
    }

    /** X[k] = sum over j of W^(j k) Y_j[k mod m], Y_j the m-point transform of x[odd * t + j]. */
    private void split(double[] re, double[] im) {
        int m = n / odd;
        double[] r = subRe, i = subIm;
        for (int j = 0; j < odd; j++) {
            for (int t = 0; t < m; t++) { r[t] = re[odd * t + j]; i[t] = im[odd * t + j]; }
            part.transform(r, i, false);
            System.arraycopy(r, 0, partRe, j * m, m);
            System.arraycopy(i, 0, partIm, j * m, m);
        }
        // X[k] = Y_0[k mod m] + sum over j >= 1 of W^(j k) Y_j[k mod m]; j k mod n kept per j by adding j each step
        int[] twiddle = twIndex;
        java.util.Arrays.fill(twiddle, 0);
        for (int k = 0, km = 0; k < n; k++) {
            double sr = partRe[km], si = partIm[km];
            for (int j = 1; j < odd; j++) {
                int tw = twiddle[j];
                double yr = partRe[j * m + km], yi = partIm[j * m + km], c = twCos[tw], s = twSin[tw];
                sr += yr * c - yi * s;
                si += yr * s + yi * c;
                tw += j;
                twiddle[j] = tw >= n ? tw - n : tw;
            }
            re[k] = sr;
            im[k] = si;
            if (++km == m) km = 0;
        }
    }

    /** Iterative decimation-in-time radix-2 with precomputed twiddles. */
    private static final class Radix2 {
        private final int n;
        private final int[] reverse;
        private final double[] cos, sin;

        Radix2(int n) {
            this.n = n;
            reverse = new int[n];
            int bits = Integer.numberOfTrailingZeros(n);
            for (int i = 0; i < n; i++) reverse[i] = bits == 0 ? 0 : Integer.reverse(i) >>> (32 - bits);
            cos = new double[n / 2 + 1];
            sin = new double[n / 2 + 1];
            for (int i = 0; i < n / 2; i++) {
                cos[i] = Math.cos(2 * Math.PI * i / n);
                sin[i] = -Math.sin(2 * Math.PI * i / n);
            }
        }

        void transform(double[] re, double[] im, boolean unused) {
            for (int i = 0; i < n; i++) {
                int j = reverse[i];
                if (j > i) {
                    double t = re[i]; re[i] = re[j]; re[j] = t;
                    t = im[i]; im[i] = im[j]; im[j] = t;
                }
            }
            for (int size = 2; size <= n; size <<= 1) {
                int half = size >> 1, step = n / size;
                for (int start = 0; start < n; start += size) {
                    for (int k = 0; k < half; k++) {
                        double wr = cos[k * step], wi = sin[k * step];
                        int a = start + k, b = a + half;
                        double tr = re[b] * wr - im[b] * wi;
                        double ti = re[b] * wi + im[b] * wr;
                        re[b] = re[a] - tr;
                        im[b] = im[a] - ti;
                        re[a] += tr;
                        im[a] += ti;
                    }
                }
            }
        }
    }
}
