package org.treps.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class FftTest {
    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3, 8, 12, 17, 64, 96, 100, 256, 1023 * 2, 15 * 4})
    void matches_the_direct_sum_and_inverts(int n) {
        Random rnd = new Random(n);
        double[] re = new double[n], im = new double[n];
        for (int i = 0; i < n; i++) { re[i] = rnd.nextGaussian(); im[i] = rnd.nextGaussian(); }
        double[] r = re.clone(), m = im.clone();
        new Fft(n).transform(r, m, false);
        for (int k = 0; k < n; k++) {
            double sr = 0, si = 0;
            for (int t = 0; t < n; t++) {
                double a = -2 * Math.PI * ((long) k * t % n) / n;
                sr += re[t] * Math.cos(a) - im[t] * Math.sin(a);
                si += re[t] * Math.sin(a) + im[t] * Math.cos(a);
            }
            assertEquals(sr, r[k], 1e-9 * n, "re " + k);
            assertEquals(si, m[k], 1e-9 * n, "im " + k);
        }
        new Fft(n).transform(r, m, true);
        for (int i = 0; i < n; i++) {
            assertEquals(re[i], r[i], 1e-10 * n);
            assertEquals(im[i], m[i], 1e-10 * n);
        }
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 5, 8, 15, 16, 48, 34})
    void dct_matches_its_definition_and_inverts(int n) {
        Random rnd = new Random(7 * n);
        double[] x = new double[n];
        for (int i = 0; i < n; i++) x[i] = rnd.nextGaussian();
        double[] t = x.clone();
        Dct d = new Dct(n);
        d.forward(t);
        for (int k = 0; k < n; k++) {
            double s = 0;
            for (int i = 0; i < n; i++) s += x[i] * Math.cos(Math.PI * k * (2 * i + 1) / (2.0 * n));
            assertEquals(s, t[k], 1e-9 * n, "coefficient " + k);
        }
        d.inverse(t);
        for (int i = 0; i < n; i++) assertEquals(x[i], t[i], 1e-10 * n);
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 5, 8, 15, 16, 48, 34, 1536})
    void two_dcts_through_one_fft_equal_two_single_ones_and_invert(int n) {
        Random rnd = new Random(11 * n);
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) { x[i] = rnd.nextGaussian(); y[i] = rnd.nextGaussian(); }
        Dct d = new Dct(n);
        double[] sx = x.clone(), sy = y.clone(), px = x.clone(), py = y.clone();
        d.forward(sx);
        d.forward(sy);
        d.forward(px, py);
        for (int k = 0; k < n; k++) {
            assertEquals(sx[k], px[k], 1e-10 * n, "x coefficient " + k);
            assertEquals(sy[k], py[k], 1e-10 * n, "y coefficient " + k);
        }
        d.inverse(px, py);
        for (int i = 0; i < n; i++) {
            assertEquals(x[i], px[i], 1e-10 * n, "x sample " + i);
            assertEquals(y[i], py[i], 1e-10 * n, "y sample " + i);
        }
    }
}
