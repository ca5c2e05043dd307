package org.treps.capture;

/** Small closed forms on symmetric 3x3 matrices, given by their upper triangle a00 a01 a02 a11 a12 a22. */
final class Sym3 {
    private Sym3() {}

    /** The smallest eigenvalue (Smith's trigonometric closed form). */
    static double smallestEigenvalue(double a, double b, double c, double d, double e, double f) {
        double p1 = b * b + c * c + e * e;
        double q = (a + d + f) / 3;
        if (p1 < 1e-30) return Math.min(a, Math.min(d, f));
        double p2 = (a - q) * (a - q) + (d - q) * (d - q) + (f - q) * (f - q) + 2 * p1;
        double p = Math.sqrt(p2 / 6);
        double ba = (a - q) / p, bb = b / p, bc = c / p, bd = (d - q) / p, be = e / p, bf = (f - q) / p;
        double det = ba * (bd * bf - be * be) - bb * (bb * bf - be * bc) + bc * (bb * be - bd * bc);
        double r = Math.max(-1, Math.min(1, det / 2));
        double phi = Math.acos(r) / 3;
        return q + 2 * p * Math.cos(phi + 2 * Math.PI / 3);
    }

    /**
     * Solves the system for {@code rhs} into {@code out} by Cramer's rule; false (out untouched) when the
     * determinant is below {@code minDet}.
     */
    static boolean solve(double a, double b, double c, double d, double e, double f,
            double r0, double r1, double r2, double minDet, double[] out) {
        double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
        double det = a * c00 + b * c01 + c * c02;
        if (!(Math.abs(det) > minDet)) return false;
        double c11 = a * f - c * c, c12 = b * c - a * e, c22 = a * d - b * b;
        double inv = 1 / det;
        out[0] = (c00 * r0 + c01 * r1 + c02 * r2) * inv;
        out[1] = (c01 * r0 + c11 * r1 + c12 * r2) * inv;
        out[2] = (c02 * r0 + c12 * r1 + c22 * r2) * inv;
        return true;
    }
}
