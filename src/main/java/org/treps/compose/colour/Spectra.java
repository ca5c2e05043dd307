package org.treps.compose.colour;

/**
 * The spectral side of the Kubelka-Munk mixer: sixteen wavelengths from 400 to 700 nm, and the 3 x 16
 * matrix that takes a reflectance spectrum to linear sRGB.
 *
 * <p>The CIE 1931 colour-matching functions are Wyman, Sloan and Shirley's multi-lobe Gaussian fit
 * ("Simple Analytic Approximations to the CIE XYZ Color Matching Functions", JCGT 2(2), 2013), so no table
 * has to be shipped; the illuminant is equal energy, and each row of the matrix is scaled so that a
 * perfect white reflector (1 at every wavelength) gives exactly (1, 1, 1), a von Kries adaptation to the
 * sRGB white. Twenty-nanometre steps are coarse for colorimetry but the mixer only needs a consistent
 * round trip, which the solver in {@link ReflectanceFit} makes exact on this same matrix.
 */
public final class Spectra {
    public static final int BANDS = 16;
    static final double FIRST_NM = 400, STEP_NM = 20;

    /** XYZ (D65) to linear sRGB, IEC 61966-2-1. */
    private static final double[][] XYZ_TO_RGB = {
            {3.2406, -1.5372, -0.4986},
            {-0.9689, 1.8758, 0.0415},
            {0.0557, -0.2040, 1.0570}};

    /** Row c, band i: how much reflectance at band i adds to linear channel c. */
    static final double[][] TO_RGB = toRgb();

    private Spectra() {}

    public static double wavelength(int band) { return FIRST_NM + STEP_NM * band; }

    /** Linear sRGB of reflectance spectrum {@code r} (BANDS values). */
    public static void rgb(double[] r, double[] out) {
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int i = 0; i < BANDS; i++) s += TO_RGB[c][i] * r[i];
            out[c] = s;
        }
    }

    private static double[][] toRgb() {
        double[][] m = new double[3][BANDS];
        for (int i = 0; i < BANDS; i++) {
            double l = wavelength(i);
            double x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) - 0.065 * lobe(l, 501.1, 20.4, 26.2);
            double y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
            double z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
            for (int c = 0; c < 3; c++) m[c][i] = XYZ_TO_RGB[c][0] * x + XYZ_TO_RGB[c][1] * y + XYZ_TO_RGB[c][2] * z;
        }
        for (double[] row : m) {
            double white = 0;
            for (double v : row) white += v;
            for (int i = 0; i < BANDS; i++) row[i] /= white;
        }
        return m;
    }

    /** A Gaussian with different widths left and right of its peak. */
    private static double lobe(double l, double mu, double left, double right) {
        double t = (l - mu) / (l < mu ? left : right);
        return Math.exp(-0.5 * t * t);
    }
}
