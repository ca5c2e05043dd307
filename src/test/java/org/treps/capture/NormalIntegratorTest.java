package org.treps.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;

class NormalIntegratorTest {
    /** The normals of z(x, row) sampled at the pixel centres (y up: ny = +dz/drow / len). */
    static NormalMap normalsOf(java.util.function.DoubleBinaryOperator z, int w, int h) {
        float[] n = new float[3 * w * h];
        double e = 1e-4;
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) {
            double p = (z.applyAsDouble(x + e, y) - z.applyAsDouble(x - e, y)) / (2 * e);
            double q = (z.applyAsDouble(x, y + e) - z.applyAsDouble(x, y - e)) / (2 * e);
            double len = Math.sqrt(p * p + q * q + 1);
            int i = 3 * (y * w + x);
            n[i] = (float) (-p / len); n[i + 1] = (float) (q / len); n[i + 2] = (float) (1 / len);
        }
        return new NormalMap(w, h, n);
    }

    static double rmsAfterMean(double[] got, java.util.function.DoubleBinaryOperator z, int w, int h) {
        double mg = 0, mz = 0;
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) { mg += got[y * w + x]; mz += z.applyAsDouble(x, y); }
        mg /= w * h; mz /= w * h;
        double s = 0;
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) {
            double d = (got[y * w + x] - mg) - (z.applyAsDouble(x, y) - mz);
            s += d * d;
        }
        return Math.sqrt(s / (w * h));
    }

    @Test
    void a_flat_field_integrates_to_zero() {
        double[] z = NormalIntegrator.integrate(NormalMap.flat(31, 17), null);
        for (double v : z) assertEquals(0, v, 1e-12);
    }

    @Test
    void a_slope_along_x_rises_one_pixel_a_pixel() {
        // a plane is the one surface the free boundary reproduces exactly
        double[] z = NormalIntegrator.integrate(normalsOf((x, y) -> 0.5 * x - 0.25 * y, 40, 24), null);
        assertEquals(0.5 * 39, z[39] - z[0], 1e-6, "rise along the top row");
        assertEquals(-0.25 * 23, z[23 * 40] - z[0], 1e-6, "rise down the first column (rows go down)");
    }

    @Test
    void a_bump_comes_back_with_its_shape_at_an_odd_size() {
        int w = 75, h = 50;
        java.util.function.DoubleBinaryOperator bump = (x, y) -> 8 * Math.exp(-((x - 30) * (x - 30) + (y - 22) * (y - 22)) / 120.0)
                + 0.05 * x;
        double[] z = NormalIntegrator.integrate(normalsOf(bump, w, h), null);
        double rms = rmsAfterMean(z, bump, w, h);
        assertTrue(rms < 0.02 * 8, "rms " + rms + " of an 8-pixel bump");
    }

    @Test
    void flattening_takes_out_a_plane_and_a_bowl() {
        int w = 20, h = 10;
        double[] z = new double[w * h];
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) z[y * w + x] = 3 + 0.2 * x - 0.1 * y + 0.01 * x * x;
        double[] plane = z.clone();
        Flatten.PLANE.apply(plane, w, h, null);
        double[] quad = z.clone();
        Flatten.QUADRATIC.apply(quad, w, h, null);
        double maxPlane = 0;
        for (int i = 0; i < z.length; i++) {
            assertEquals(0, quad[i], 1e-9);
            maxPlane = Math.max(maxPlane, Math.abs(plane[i]));
        }
        assertTrue(maxPlane > 0.1, "a plane cannot take out the bowl");
    }
}
