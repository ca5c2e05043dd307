package org.treps.capture;

/**
 * The fit of {@link PhotometricFit}, pixel by pixel with every observation of the pixel at hand: all passes run on
 * one pixel's observations while they sit in the CPU's cache, the sums in local doubles. The same steps, weights
 * and thresholds as the streamed passes; tests hold the two to each other. One instance a thread.
 */
final class RowFit {
    private final int k;
    private final double[] lx, ly, lz;
    private final double fullSpread;
    /** Σ l lᵀ over every light: the first pass's matrix wherever no observation is clipped or black. */
    private final double fa, fb, fc, fd, fe, ff;
    private final double[] solved = new double[3];

    RowFit(LightSet lights) {
        k = lights.count();
        lx = new double[k];
        ly = new double[k];
        lz = new double[k];
        for (int j = 0; j < k; j++) { lx[j] = lights.x(j); ly[j] = lights.y(j); lz[j] = lights.z(j); }
        fullSpread = lights.spread();
        double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;
        for (int j = 0; j < k; j++) { a += lx[j] * lx[j]; b += lx[j] * ly[j]; c += lx[j] * lz[j]; d += ly[j] * ly[j]; e += ly[j] * lz[j]; f += lz[j] * lz[j]; }
        fa = a; fb = b; fc = c; fd = d; fe = e; ff = f;
    }

    /**
     * Fits row pixels {@code 0..w-1}.
     *
     * @param rgb     per photo, the row in linear RGB
     * @param lum     per photo, the row's luminance, negative where clipped
     * @param offset  where the row starts in the maps
     */
    void fit(float[][] rgb, float[][] lum, int w, int offset, boolean[] excluded, float[] normals, float[] albedo, float[] confidence) {
        for (int x = 0; x < w; x++) {
            int p = offset + x;
            normals[3 * p] = 0; normals[3 * p + 1] = 0; normals[3 * p + 2] = 1;
            if (excluded != null && excluded[p]) continue;
            double gx = 0, gy = 0, gz = 0, cond = 0;
            boolean valid = false;
            for (int pass = 0; pass < PhotometricFit.PASSES - 1; pass++) {
                double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0, r0 = 0, r1 = 0, r2 = 0;
                boolean first = pass == 0 || !valid;
                if (first) {
                    // the first fit's matrix is every light's less those left out: three products an observation, not nine
                    a = fa; b = fb; c = fc; d = fd; e = fe; f = ff;
                    for (int j = 0; j < k; j++) {
                        float L = lum[j][x];
                        double X = lx[j], Y = ly[j], Z = lz[j];
                        if (L < 0 || !(L > PhotometricFit.DARK)) {
                            a -= X * X; b -= X * Y; c -= X * Z; d -= Y * Y; e -= Y * Z; f -= Z * Z;
                        } else {
                            r0 += L * X; r1 += L * Y; r2 += L * Z;
                        }
                    }
                }
                double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
                double inv = 1 / (PhotometricFit.SCALE_REL * rho + PhotometricFit.SCALE_ABS), cut = PhotometricFit.cutoff(pass);
                for (int j = 0; j < k && !first; j++) {
                    float L = lum[j][x];
                    if (L < 0) continue;
                    double wt;
                    {
                        double pr = gx * lx[j] + gy * ly[j] + gz * lz[j];
                        if (!(rho > 0) || pr < PhotometricFit.MIN_COS * rho) continue;
                        wt = PhotometricFit.tukey((L - pr) * inv, cut);
                        if (wt <= 0) continue;
                    }
                    double X = lx[j], Y = ly[j], Z = lz[j], wl = wt * L;
                    a += wt * X * X; b += wt * X * Y; c += wt * X * Z; d += wt * Y * Y; e += wt * Y * Z; f += wt * Z * Z;
                    r0 += wl * X; r1 += wl * Y; r2 += wl * Z;
                }
                double trace = a + d + f;
                valid = trace >= 3 && Sym3.solve(a, b, c, d, e, f, r0, r1, r2, 1e-9 * trace * trace * trace, solved) && solved[2] > 0;
                if (valid) { gx = solved[0]; gy = solved[1]; gz = solved[2]; }
                if (pass == PhotometricFit.PASSES - 2) cond = valid ? Math.min(1, Sym3.smallestEigenvalue(a, b, c, d, e, f) / trace / fullSpread) : 0;
            }
            // the last pass: albedo per channel and the agreement on the final normal
            double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
            boolean fitted = valid && rho > 0;
            double inv = 1 / (PhotometricFit.SCALE_REL * rho + PhotometricFit.SCALE_ABS), cut = PhotometricFit.cutoff(PhotometricFit.PASSES - 1);
            double ss = 0, sw = 0, sll = 0, sls = 0, sr = 0, sg = 0, sb = 0;
            for (int j = 0; j < k; j++) {
                float L = lum[j][x];
                if (L < 0) continue;
                double wt, s;
                if (fitted) {
                    double pr = gx * lx[j] + gy * ly[j] + gz * lz[j];
                    if (pr < PhotometricFit.MIN_COS * rho) continue;
                    wt = PhotometricFit.tukey((L - pr) * inv, cut);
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
