package org.treps.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class Sym3Test {
    @Test
    void acos_matches_the_library_to_1e_7() {
        for (int i = -100000; i <= 100000; i++) {
            double x = i / 100000.0;
            assertEquals(Math.acos(x), Sym3.acos(x), 1e-7, "acos(" + x + ")");
        }
    }

    /** The closed form against Jacobi rotations, which share nothing with it. */
    @Test
    void smallest_eigenvalue_matches_jacobi_rotations() {
        Random rnd = new Random(22);
        for (int t = 0; t < 20000; t++) {
            // Σ l lᵀ of a few random unit lights, as the fit builds it: symmetric, positive semi-definite
            double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;
            int n = 1 + rnd.nextInt(6);
            for (int k = 0; k < n; k++) {
                double x = rnd.nextGaussian(), y = rnd.nextGaussian(), z = rnd.nextGaussian(), len = Math.sqrt(x * x + y * y + z * z);
                x /= len; y /= len; z /= len;
                a += x * x; b += x * y; c += x * z; d += y * y; e += y * z; f += z * z;
            }
            double[][] m = {{a, b, c}, {b, d, e}, {c, e, f}};
            double smallest = jacobiSmallest(m);
            assertEquals(smallest, Sym3.smallestEigenvalue(a, b, c, d, e, f), 1e-6 * (a + d + f), "matrix " + t);
        }
    }

    private static double jacobiSmallest(double[][] m) {
        for (int sweep = 0; sweep < 50; sweep++)
            for (int p = 0; p < 3; p++)
                for (int q = p + 1; q < 3; q++) {
                    if (Math.abs(m[p][q]) < 1e-300) continue;
                    double theta = 0.5 * Math.atan2(2 * m[p][q], m[q][q] - m[p][p]);
                    double cs = Math.cos(theta), sn = Math.sin(theta);
                    for (int k = 0; k < 3; k++) {   // columns p, q
                        double mp = m[k][p], mq = m[k][q];
                        m[k][p] = cs * mp - sn * mq;
                        m[k][q] = sn * mp + cs * mq;
                    }
                    for (int k = 0; k < 3; k++) {   // rows p, q
                        double mp = m[p][k], mq = m[q][k];
                        m[p][k] = cs * mp - sn * mq;
                        m[q][k] = sn * mp + cs * mq;
                    }
                }
        return Math.min(m[0][0], Math.min(m[1][1], m[2][2]));
    }
}
