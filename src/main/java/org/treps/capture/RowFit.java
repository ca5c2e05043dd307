package org.treps.capture;

/**
 * The fit of {@link PhotometricFit}, pixel by pixel with every observation of the pixel at hand: all passes run on
 * one pixel's observations while they sit in the CPU's cache, the sums in local doubles. The same steps, weights
 * and thresholds as the streamed passes; tests hold the two to each other. One instance a thread.
 */
final class RowFit {
    private final int k;
    private final double[] lx, ly, lz;
    /** Each light's products l lᵀ (xx, xy, xz, yy, yz, zz), six multiplications an observation fewer. */
    private final double[] xx, xy, xz, yy, yz, zz;
    private final double fullSpread;
    /** Σ l lᵀ over every light: the first pass's matrix wherever no observation is clipped or black. */
    private final double fa, fb, fc, fd, fe, ff;
    private final double[] solved = new double[3];

    RowFit(LightSet lights) {
        k = lights.count();
        lx = new double[k];
        ly = new double[k];
        lz = new double[k];
        xx = new double[k]; xy = new double[k]; xz = new double[k]; yy = new double[k]; yz = new double[k]; zz = new double[k];
        for (int j = 0; j < k; j++) {
            lx[j] = lights.x(j); ly[j] = lights.y(j); lz[j] = lights.z(j);
            xx[j] = lx[j] * lx[j]; xy[j] = lx[j] * ly[j]; xz[j] = lx[j] * lz[j]; yy[j] = ly[j] * ly[j]; yz[j] = ly[j] * lz[j]; zz[j] = lz[j] * lz[j];
        }
        fullSpread = lights.spread();
        double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;
        for (int j = 0; j < k; j++) { a += lx[j] * lx[j]; b += lx[j] * ly[j]; c += lx[j] * lz[j]; d += ly[j] * ly[j]; e += ly[j] * lz[j]; f += lz[j] * lz[j]; }
        fa = a; fb = b; fc = c; fd = d; fe = e; ff = f;
    }

    /**
     * Fits row pixels {@code 0..w-1}.
     *
     * @param rgb     per photo, the row in linear RGB
     * @param lum     the row's luminance, photo j of pixel x at {@code x k + j}, negative where clipped
     * @param offset  where the row starts in the maps
     */
    void fit(float[][] rgb, float[] lum, int w, int offset, boolean[] excluded, float[] normals, float[] albedo, float[] confidence) {
        for (int x = 0; x < w; x++) {
            int p = offset + x;
            normals[3 * p] = 0; normals[3 * p + 1] = 0; normals[3 * p + 2] = 1;
            if (excluded != null && excluded[p]) continue;
            int base = x * k;
            double gx = 0, gy = 0, gz = 0, cond = 0;
            boolean valid = false;
            for (int pass = 0; pass < PhotometricFit.PASSES - 1; pass++) {
                double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0, r0 = 0, r1 = 0, r2 = 0;
                boolean first = pass == 0 || !valid;
                if (first) {
                    // the first fit's matrix is every light's less those left out: three products an observation, not nine
                    a = fa; b = fb; c = fc; d = fd; e = fe; f = ff;
                    for (int j = 0; j < k; j++) {
                        float L = lum[base + j];
                        if (L < 0 || !(L > PhotometricFit.DARK)) {
                            a -= xx[j]; b -= xy[j]; c -= xz[j]; d -= yy[j]; e -= yz[j]; f -= zz[j];
                        } else {
                            r0 += L * lx[j]; r1 += L * ly[j]; r2 += L * lz[j];
                        }
                    }
                }
                double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
                // the residual in units of the cut-off: one division a pass, not one an observation
                double inv = 1 / ((PhotometricFit.SCALE_REL * rho + PhotometricFit.SCALE_ABS) * PhotometricFit.cutoff(pass));
                for (int j = 0; j < k && !first; j++) {
                    float L = lum[base + j];
                    if (L < 0) continue;
                    double wt;
                    {
                        double pr = gx * lx[j] + gy * ly[j] + gz * lz[j];
                        if (!(rho > 0) || pr < PhotometricFit.MIN_COS * rho) continue;
                        wt = PhotometricFit.tukey((L - pr) * inv, 1);
                        if (wt <= 0) continue;
                    }
                    double wl = wt * L;
                    a += wt * xx[j]; b += wt * xy[j]; c += wt * xz[j]; d += wt * yy[j]; e += wt * yz[j]; f += wt * zz[j];
                    r0 += wl * lx[j]; r1 += wl * ly[j]; r2 += wl * lz[j];
                }
                double trace = a + d + f;
                valid = trace >= 3 && Sym3.solve(a, b, c, d, e, f, r0, r1, r2, 1e-9 * trace * trace * trace, solved) && solved[2] > 0;
                if (valid) { gx = solved[0]; gy = solved[1]; gz = solved[2]; }
                if (pass == PhotometricFit.PASSES - 2) cond = valid ? Math.min(1, Sym3.smallestEigenvalue(a, b, c, d, e, f) / trace / fullSpread) : 0;
            }
            // the last pass: albedo per channel and the agreement on the final normal
            double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
            boolean fitted = valid && rho > 0;
            double inv = 1 / ((PhotometricFit.SCALE_REL * rho + PhotometricFit.SCALE_ABS) * PhotometricFit.cutoff(PhotometricFit.PASSES - 1));
            double ss = 0, sw = 0, sll = 0, sls = 0, sr = 0, sg = 0, sb = 0;
            for (int j = 0; j < k; j++) {
                float L = lum[base + j];
                if (L < 0) continue;
                double wt, s;
                if (fitted) {
                    double pr = gx * lx[j] + gy * ly[j] + gz * lz[j];
                    if (pr < PhotometricFit.MIN_COS * rho) continue;
                    wt = PhotometricFit.tukey((L - pr) * inv, 1);
                    if (wt <= 0) continue;
                    s = pr / rho;
                } else {
                    wt = 1;
                    s = lz[j];
                }
                ss += wt * s * s; sw += wt; sll += wt * L * L; sls += wt * L * s;
                float[] row = rgb[j];
                sr += wt * row[3 * x] * s; sg += wt * row[3 * x + 1] * s; sb += wt * row[3 * x + 2] * s;
            }
            if (fitted) { normals[3 * p] = (float) (gx / rho); normals[3 * p + 1] = (float) (gy / rho); normals[3 * p + 2] = (float) (gz / rho); }
            if (ss > 0) {
                albedo[3 * p] = (float) Math.max(0, sr / ss); albedo[3 * p + 1] = (float) Math.max(0, sg / ss); albedo[3 * p + 2] = (float) Math.max(0, sb / ss);
            }
            if (fitted && sw >= 3 && ss > 0) confidence[p] = (float) PhotometricFit.confidence(ss, sw, sll, sls, cond);
        }
    }
}
