package org.treps.capture;

/**
 * The fit of {@link PhotometricFit} on a run of a row's pixels at once, each pixel a lane: for each photo the inner
 * loop walks the pixels, so the weights and the normal equations of 16 pixels are one set of vector instructions
 * (the JIT vectorises these loops; the same arithmetic pixel by pixel, observation by observation, cost twice
 * the CPU). The decisions of the streamed passes are arithmetic here: a clipped sample or one left out of the first
 * fit is a 0/1 factor, Tukey's biweight is {@code max(0, 1 - u²)²}, a light under the pixel's 3° horizon drives
 * {@code 1 - u²} below 0, and a pixel whose last fit failed blends in the first fit's weights. The same steps,
 * weights and thresholds as the streamed passes; tests hold the two to each other. One instance a thread.
 */
final class LaneFit {
    /** Pixels fitted together: their accumulators and scratch stay in the L1 cache, the row's samples in L2. */
    static final int LANES = 256;
    /** Scales a light's depth under the horizon to at least 1 for any depth a float can tell from 0. */
    private static final float BELOW = 1e30f;

    private final int k, w;
    private final float[] lx, ly, lz, xx, xy, xz, yy, yz, zz;
    private final double fullSpread;
    private final double[] solved = new double[3];
    // per pixel of the row: the current fit, its residual scale, horizon, and whether it has failed (1) or not (0)
    private final float[] gx, gy, gz, inv, horizon, failed, invRho;
    private final boolean[] valid;
    private final double[] cond;
    /** Scratch: an observation's weight, its s = n · l, and the weight times s and times L. */
    private final float[] wt, sv, ws, wl;
    // the accumulators: Σw l lᵀ and Σw L l in the fits; Σw s², Σw, Σw L², Σw L s, Σw I_c s in the last pass
    private final float[] sa, sb, sc, sd, se, sf, r0, r1, r2;
    private final float[][] sums;
    /** Per light: xx, xy, xz, yy, yz, zz, x, y, z. */
    private final float[][] products;

    LaneFit(LightSet lights, int width) {
        k = lights.count();
        w = width;
        lx = new float[k]; ly = new float[k]; lz = new float[k];
        xx = new float[k]; xy = new float[k]; xz = new float[k]; yy = new float[k]; yz = new float[k]; zz = new float[k];
        for (int j = 0; j < k; j++) {
            double x = lights.x(j), y = lights.y(j), z = lights.z(j);
            lx[j] = (float) x; ly[j] = (float) y; lz[j] = (float) z;
            xx[j] = (float) (x * x); xy[j] = (float) (x * y); xz[j] = (float) (x * z);
            yy[j] = (float) (y * y); yz[j] = (float) (y * z); zz[j] = (float) (z * z);
        }
        fullSpread = lights.spread();
        gx = new float[w]; gy = new float[w]; gz = new float[w]; inv = new float[w]; horizon = new float[w]; failed = new float[w]; invRho = new float[w];
        valid = new boolean[w];
        cond = new double[w];
        wt = new float[w]; sv = new float[w]; ws = new float[w]; wl = new float[w];
        sa = new float[w]; sb = new float[w]; sc = new float[w]; sd = new float[w]; se = new float[w]; sf = new float[w];
        r0 = new float[w]; r1 = new float[w]; r2 = new float[w];
        sums = new float[][] {sa, sb, sc, sd, se, sf, r0, r1, r2};
        products = new float[k][];
        for (int j = 0; j < k; j++) products[j] = new float[] {xx[j], xy[j], xz[j], yy[j], yz[j], zz[j], lx[j], ly[j], lz[j]};
    }

    /** One row's samples, planar: photo j's pixel x at {@code [j][x]}. */
    static final class Row {
        final int w;
        final float[][] red, green, blue, lum;
        /** 1 where no channel is clipped; {@code first}: 1 where also not black, the first fit's observations. */
        final float[][] usable, first;

        Row(int photos, int w) {
            this.w = w;
            red = new float[photos][w]; green = new float[photos][w]; blue = new float[photos][w]; lum = new float[photos][w];
            usable = new float[photos][w]; first = new float[photos][w];
        }

        /** Reads photo j's part, row y of {@code photo}. */
        void set(int j, PhotoSet.Photo photo, int y) {
            float[] red = this.red[j], green = this.green[j], blue = this.blue[j], lum = this.lum[j], usable = this.usable[j], first = this.first[j];
            photo.row(y, red, green, blue);
            for (int x = 0; x < w; x++) lum[x] = PhotometricFit.luminance(red[x], green[x], blue[x]);
            for (int x = 0; x < w; x++) {
                boolean ok = red[x] < PhotometricFit.SATURATED && green[x] < PhotometricFit.SATURATED && blue[x] < PhotometricFit.SATURATED;
                usable[x] = ok ? 1 : 0;
                first[x] = ok && lum[x] > PhotometricFit.DARK ? 1 : 0;
            }
        }
    }

    /** Fits the row's pixels, writing pixel x to map pixel {@code offset + x}. */
    void fit(Row row, int offset, boolean[] excluded, float[] normals, float[] albedo, float[] confidence) {
        for (int x0 = 0; x0 < row.w; x0 += LANES) fitLanes(row, x0, Math.min(x0 + LANES, row.w), offset, excluded, normals, albedo, confidence);
    }

    private void fitLanes(Row row, int x0, int x1, int offset, boolean[] excluded, float[] normals, float[] albedo, float[] confidence) {
        for (float[] a : new float[][] {gx, gy, gz}) java.util.Arrays.fill(a, x0, x1, 0);
        java.util.Arrays.fill(failed, x0, x1, 1);
        for (int pass = 0; pass < PhotometricFit.PASSES - 1; pass++) {
            prepare(x0, x1, pass);
            clear(x0, x1);
            for (int j = 0; j < k; j++) accumulateFit(row, j, pass, x0, x1);
            solve(x0, x1, pass == PhotometricFit.PASSES - 2);
        }
        prepare(x0, x1, PhotometricFit.PASSES - 1);
        settle(x0, x1);
        clear(x0, x1);
        for (int j = 0; j < k; j++) accumulateLast(row, j, x0, x1);
        write(x0, x1, offset, excluded, normals, albedo, confidence);
    }

    // Each accumulation below goes through one call site in a loop over the sums, so the JIT compiles one copy of each
    // small vector loop, not nine: inlined nine times over, the fit took C2 1.8 s of CPU to compile, a third of a capture's.

    /** Photo j's observations into the normal equations: the first fit's weights, or Tukey's on the current fit. */
    private void accumulateFit(Row row, int j, int pass, int x0, int x1) {
        // the first fit weighs every usable, unblackened observation 1: no residuals to weigh yet
        float[] weight = pass == 0 ? row.first[j] : fitWeights(row.lum[j], row.usable[j], row.first[j], x0, x1, lx[j], ly[j], lz[j]);
        float[] lum = row.lum[j];
        for (int q = 0; q < 6; q++) addScaled(sums[q], weight, products[j][q], x0, x1);
        for (int q = 0; q < 3; q++) addProduct(sums[6 + q], weight, lum, products[j][6 + q], x0, x1);
    }

    /** Into sa..r0: Σw s², Σw, Σw L², Σw L s, Σw R s, Σw G s, Σw B s on the final normal. */
    private void accumulateLast(Row row, int j, int x0, int x1) {
        float[] lum = row.lum[j];
        lastWeights(lum, row.usable[j], x0, x1, lx[j], ly[j], lz[j]);
        float[][] of = {ws, wl, ws, ws, ws, ws}, by = {sv, lum, lum, row.red[j], row.green[j], row.blue[j]};
        float[][] into = {sa, sc, sd, se, sf, r0};
        for (int q = 0; q < 6; q++) addProduct(into[q], of[q], by[q], 1, x0, x1);
        addScaled(sb, wt, 1, x0, x1);
    }

    /** g = m⁻¹ b for each pixel whose weighted lights are at least 3 and spread; the spread itself after the last fit. */
    private void solve(int x0, int x1, boolean lastFit) {
        for (int i = x0; i < x1; i++) {
            double a = sa[i], b = sb[i], c = sc[i], d = sd[i], e = se[i], f = sf[i];
            double trace = a + d + f;
            boolean ok = trace >= 3 && Sym3.solve(a, b, c, d, e, f, r0[i], r1[i], r2[i], 1e-9 * trace * trace * trace, solved) && solved[2] > 0;
            valid[i] = ok;
            if (ok) { gx[i] = (float) solved[0]; gy[i] = (float) solved[1]; gz[i] = (float) solved[2]; }
            failed[i] = ok ? 0 : 1;
            if (lastFit) cond[i] = ok ? Math.min(1, Sym3.smallestEigenvalue(a, b, c, d, e, f) / trace / fullSpread) : 0;
        }
    }

    private void write(int x0, int x1, int offset, boolean[] excluded, float[] normals, float[] albedo, float[] confidence) {
        for (int i = x0; i < x1; i++) {
            int p = offset + i;
            normals[3 * p] = 0; normals[3 * p + 1] = 0; normals[3 * p + 2] = 1;
            albedo[3 * p] = 0; albedo[3 * p + 1] = 0; albedo[3 * p + 2] = 0;
            confidence[p] = 0;
            if (excluded != null && excluded[p]) continue;
            boolean fitted = failed[i] == 0;
            double ss = sa[i], sw = sb[i], sll = sc[i], sls = sd[i];
            if (fitted) {
                double rho = 1 / (double) invRho[i];
                normals[3 * p] = (float) (gx[i] / rho); normals[3 * p + 1] = (float) (gy[i] / rho); normals[3 * p + 2] = (float) (gz[i] / rho);
            }
            if (ss > 0) {
                albedo[3 * p] = (float) Math.max(0, se[i] / ss); albedo[3 * p + 1] = (float) Math.max(0, sf[i] / ss); albedo[3 * p + 2] = (float) Math.max(0, r0[i] / ss);
            }
            if (fitted && sw >= 3 && ss > 0) confidence[p] = (float) PhotometricFit.confidence(ss, sw, sll, sls, cond[i]);
        }
    }

    /** Marks the pixels whose fit failed for the last pass, and keeps 1 / |g| of the others. */
    private void settle(int x0, int x1) {
        for (int i = x0; i < x1; i++) {
            double rho = Math.sqrt((double) gx[i] * gx[i] + (double) gy[i] * gy[i] + (double) gz[i] * gz[i]);
            boolean fitted = valid[i] && rho > 0;
            failed[i] = fitted ? 0 : 1;
            invRho[i] = fitted ? (float) (1 / rho) : 0;
        }
    }

    /** Each pixel's residual scale (in units of this pass's cut-off) and horizon on its current fit. */
    private void prepare(int x0, int x1, int pass) {
        float rel = (float) (PhotometricFit.SCALE_REL * PhotometricFit.cutoff(pass)), abs = (float) (PhotometricFit.SCALE_ABS * PhotometricFit.cutoff(pass));
        float minCos = (float) PhotometricFit.MIN_COS;
        float[] gx = this.gx, gy = this.gy, gz = this.gz, inv = this.inv, horizon = this.horizon;
        for (int i = x0; i < x1; i++) {
            float rho = (float) Math.sqrt(gx[i] * gx[i] + gy[i] * gy[i] + gz[i] * gz[i]);
            inv[i] = 1 / (rel * rho + abs);
            horizon[i] = minCos * rho;
        }
    }

    private void clear(int x0, int x1) {
        for (float[] s : sums) java.util.Arrays.fill(s, x0, x1, 0);
    }

    // The loops below are kept this small on purpose: C2 vectorises a loop only once it has unrolled it, and it does not
    // unroll a body of more than about 60 nodes (LoopUnrollLimit); all nine sums in one loop ran 5x slower, scalar.

    /** The weights of one photo's observations: Tukey's on the current fit, or the first fit's where the last one failed. */
    private float[] fitWeights(float[] lum, float[] usable, float[] first, int x0, int x1, float ax, float ay, float az) {
        tukey(lum, x0, x1, ax, ay, az);
        float[] failed = this.failed, wt = this.wt;
        for (int i = x0; i < x1; i++) {
            float f = failed[i], t = wt[i];
            wt[i] = (1 - f) * (t * t * usable[i]) + f * first[i];
        }
        return wt;
    }

    /** The last pass's weights on the final normal and s = n · l (an unfitted pixel: every unclipped sample, s = l_z). */
    private void lastWeights(float[] lum, float[] usable, int x0, int x1, float ax, float ay, float az) {
        tukey(lum, x0, x1, ax, ay, az);
        float[] failed = this.failed, wt = this.wt, sv = this.sv, invRho = this.invRho, ws = this.ws;
        for (int i = x0; i < x1; i++) {
            float f = failed[i], t = wt[i];
            wt[i] = ((1 - f) * t * t + f) * usable[i];
        }
        for (int i = x0; i < x1; i++) {
            float f = failed[i];
            sv[i] = (1 - f) * sv[i] * invRho[i] + f * az;
        }
        for (int i = x0; i < x1; i++) ws[i] = wt[i] * sv[i];
        float[] wl = this.wl;
        for (int i = x0; i < x1; i++) wl[i] = wt[i] * lum[i];
    }

    /**
     * Into {@code sv} the prediction {@code g · l}, into {@code wt} the root of Tukey's biweight: {@code max(0, 1 - u²)}, u the
     * residual over the cut-off, and 0 for a light under the horizon.
     */
    private void tukey(float[] lum, int x0, int x1, float ax, float ay, float az) {
        float[] gx = this.gx, gy = this.gy, gz = this.gz, inv = this.inv, horizon = this.horizon, wt = this.wt, sv = this.sv;
        for (int i = x0; i < x1; i++) sv[i] = gx[i] * ax + gy[i] * ay + gz[i] * az;
        for (int i = x0; i < x1; i++) {
            float u = (lum[i] - sv[i]) * inv[i];
            wt[i] = 1f - u * u;
        }
        for (int i = x0; i < x1; i++) wt[i] = Math.max(0f, wt[i] - Math.max(0f, (horizon[i] - sv[i]) * BELOW));
    }

    private static void addScaled(float[] acc, float[] a, float c, int x0, int x1) {
        for (int i = x0; i < x1; i++) acc[i] += a[i] * c;
    }

    private static void addProduct(float[] acc, float[] a, float[] b, float c, int x0, int x1) {
        for (int i = x0; i < x1; i++) acc[i] += a[i] * b[i] * c;
    }

}
