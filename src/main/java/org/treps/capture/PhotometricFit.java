package org.treps.capture;

import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;
import java.util.stream.IntStream;
import org.treps.model.NormalMap;
import org.treps.model.Progress;

/**
 * Lambertian photometric stereo, robust to cast shadows and highlights, streamed over the photos
 * (docs/decisions/capture-reweighted-fit.md says why it reweights rather than sorts):
 * <ol>
 * <li>a least-squares fit of {@code I = g · l} on each pixel's luminance, leaving out clipped and black
 *     observations;</li>
 * <li>{@link #ITERATIONS} reweighted fits: an observation far from what the last fit predicts (a cast shadow,
 *     much darker; a highlight, much brighter) or lit from under 3° above the pixel's own horizon gets a
 *     Tukey biweight of 0, small residuals keep about 1;</li>
 * <li>a last pass for the albedo of each colour channel on the final normal, and the confidence.</li>
 * </ol>
 * Each pass reads every photo once and keeps only the per-pixel normal equations (13 floats a pixel, not
 * one image a photo). The photos, lights and mask are not modified.
 */
public final class PhotometricFit {
    /** Linear samples at or above this are clipped: they say only that the pixel was at least this bright. */
    public static final float SATURATED = 0.995f;
    /** Linear luminance below this (about sRGB 6/255) is shadow or noise in the first fit. */
    static final float DARK = 0.002f;
    static final int ITERATIONS = 2;
    /** A light this little above the fitted pixel's horizon (cos 87°) adds noise, not direction. */
    static final double MIN_COS = 0.05;
    /** The residual scale: a tenth of the pixel's albedo, plus the noise floor of an 8-bit photo's shadows. */
    static final double SCALE_REL = 0.1, SCALE_ABS = 0.004;

    private PhotometricFit() {}

    /**
     * @param excluded pixels left out of the fit (a reference sphere), null for none; they come out flat with 0 confidence
     * @param progress hears photos read over all passes
     * @throws IllegalArgumentException when the photo and light counts differ
     * @throws CancellationException when {@code cancelled} turns true between two photos
     */
    public static CaptureMaps fit(PhotoSet photos, LightSet lights, boolean[] excluded, Progress progress, BooleanSupplier cancelled) {
        int k = photos.count();
        if (k != lights.count()) throw new IllegalArgumentException(k + " photos but " + lights.count() + " lights");
        return photos.held() ? fitHeld(photos, lights, excluded, progress, cancelled) : fitStreamed(photos, lights, excluded, progress, cancelled);
    }

    static final int PASSES = 2 + ITERATIONS;

    /** Tukey's cut-off of a pass, in residual scales: wide while the first fit may still carry shadows, then tighter. */
    static double cutoff(int pass) {
        double[] cutoffs = {6, 4, 3};
        return pass == 0 || pass == PASSES - 1 ? cutoffs[cutoffs.length - 1] : cutoffs[Math.min(pass - 1, cutoffs.length - 1)];
    }

    /** One pass of one photo's row over the accumulators, pixel {@code x} of the row at accumulator {@code offset + x}. */
    private static void pass(Accumulators acc, int pass, float[] rgb, int w, int offset, int imageOffset, boolean[] excluded,
            double lx, double ly, double lz) {
        double cutoff = cutoff(pass);
        boolean first = pass == 0, last = pass == PASSES - 1;
        for (int x = 0; x < w; x++) {
            if (excluded != null && excluded[imageOffset + x]) continue;
            int i = offset + x;
            float r = rgb[3 * x], g = rgb[3 * x + 1], b = rgb[3 * x + 2];
            if (first) acc.addFirst(i, r, g, b, lx, ly, lz);
            else if (last) acc.addFinal(i, r, g, b, lx, ly, lz, cutoff);
            else acc.addReweighted(i, r, g, b, lx, ly, lz, cutoff);
        }
    }

    /**
     * Every photo is in memory: each row is fitted through all its passes at once, 256 pixels at a time as the lanes of
     * {@link LaneFit}, its accumulators small enough to stay in the CPU's cache. The steps are the streamed fit's.
     */
    private static CaptureMaps fitHeld(PhotoSet photos, LightSet lights, boolean[] excluded, Progress progress, BooleanSupplier cancelled) {
        int k = photos.count(), w = photos.width(), h = photos.height(), n = w * h;
        PhotoSet.Photo[] all = new PhotoSet.Photo[k];
        java.util.concurrent.atomic.AtomicLong read = new java.util.concurrent.atomic.AtomicLong();
        // decoding is most of the time: two photos at once on two cores
        IntStream.range(0, k).parallel().forEach(j -> {
            if (cancelled.getAsBoolean()) return;
            all[j] = photos.photo(j);
            progress.update(read.incrementAndGet(), 2L * k);
        });
        if (cancelled.getAsBoolean()) throw new CancellationException("capture cancelled");
        float[] normals = new float[3 * n], albedo = new float[3 * n], confidence = new float[n];
        double spread = lights.spread();
        int bands = Math.max(1, Math.min(h, 64));
        java.util.concurrent.atomic.AtomicInteger bandsDone = new java.util.concurrent.atomic.AtomicInteger();
        IntStream.range(0, bands).parallel().forEach(band -> {
            LaneFit fit = new LaneFit(lights, w);
            LaneFit.Row row = new LaneFit.Row(k, w);
            for (int y = band * h / bands; y < (band + 1) * h / bands; y++) {
                if (cancelled.getAsBoolean()) return;
                for (int j = 0; j < k; j++) row.set(j, all[j], y);
                fit.fit(row, y * w, excluded, normals, albedo, confidence);
            }
            int d = bandsDone.incrementAndGet();
            progress.update(k + (long) d * k / bands, 2L * k);
        });
        if (cancelled.getAsBoolean()) throw new CancellationException("capture cancelled");
        return new CaptureMaps(new NormalMap(w, h, normals), albedo, confidence);
    }

    /** The photos are read anew on each pass: per-pixel accumulators for the whole image, one photo at a time. */
    private static CaptureMaps fitStreamed(PhotoSet photos, LightSet lights, boolean[] excluded, Progress progress, BooleanSupplier cancelled) {
        int k = photos.count(), w = photos.width(), h = photos.height(), n = w * h;
        Accumulators acc = new Accumulators(n);
        long[] done = {0};
        for (int pass = 0; pass < PASSES; pass++) {
            int thisPass = pass;
            acc.clear();
            for (int j = 0; j < k; j++) {
                if (cancelled.getAsBoolean()) throw new CancellationException("capture cancelled");
                PhotoSet.Photo photo = photos.photo(j);
                double lx = lights.x(j), ly = lights.y(j), lz = lights.z(j);
                IntStream.range(0, h).parallel().forEach(y -> {
                    float[] rgb = ROW.get();
                    if (rgb.length < 3 * w) ROW.set(rgb = new float[3 * w]);
                    photo.row(y, rgb);
                    pass(acc, thisPass, rgb, w, y * w, y * w, excluded, lx, ly, lz);
                });
                progress.update(++done[0], (long) PASSES * k);
            }
            if (pass < PASSES - 1) acc.solve(pass == PASSES - 2, lights.spread());
        }
        float[] normals = new float[3 * n], albedo = new float[3 * n], confidence = new float[n];
        acc.result(0, normals, albedo, confidence, excluded);
        return new CaptureMaps(new NormalMap(w, h, normals), albedo, confidence);
    }

    private static final ThreadLocal<float[]> ROW = ThreadLocal.withInitial(() -> new float[0]);

    /**
     * From the last pass's sums (Σw s², Σw, Σw L², Σw L s) and the weighted lights' spread against the whole set's:
     * coverage (0 at 2 usable observations, 1 from 6) x spread (1 from half the set's) x agreement (1 for a
     * Lambertian fit, 0.5 where the luminance residual is a tenth of the albedo).
     */
    static double confidence(double ss, double sw, double sll, double sls, double cond) {
        double rhoL = sls / ss;
        double rms = Math.sqrt(Math.max(0, sll - rhoL * sls) / sw);
        double rel = rms / (Math.abs(rhoL) + 1e-4);
        double coverage = Math.min(1, (sw - 2) / 4);
        double spread = Math.min(1, 2 * cond);
        double agreement = 1 / (1 + (rel / 0.1) * (rel / 0.1));
        return coverage * spread * agreement;
    }

    static float luminance(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }

    static double tukey(double e, double c) {
        double u = c == 1 ? e : e / c;
        if (u <= -1 || u >= 1) return 0;
        double t = 1 - u * u;
        return t * t;
    }

    /**
     * Per pixel: the scaled normal {@code g} (3), the weighted normal equations {@code m} (6) and right-hand side
     * {@code b} (3), and the light spread {@code cond}. The last pass reuses m and b for its own sums.
     */
    private static final class Accumulators {
        final int n;
        final float[] g, m, b, cond;
        final boolean[] valid;

        Accumulators(int n) {
            this.n = n;
            g = new float[3 * n];
            m = new float[6 * n];
            b = new float[3 * n];
            cond = new float[n];
            valid = new boolean[n];
        }

        void clear() {
            java.util.Arrays.fill(m, 0);
            java.util.Arrays.fill(b, 0);
        }

        void add(int i, double wt, double L, double lx, double ly, double lz) {
            if (wt <= 0) return;
            int o = 6 * i;
            m[o] += wt * lx * lx; m[o + 1] += wt * lx * ly; m[o + 2] += wt * lx * lz;
            m[o + 3] += wt * ly * ly; m[o + 4] += wt * ly * lz; m[o + 5] += wt * lz * lz;
            double wl = wt * L;
            b[3 * i] += wl * lx; b[3 * i + 1] += wl * ly; b[3 * i + 2] += wl * lz;
        }

        void addFirst(int i, float r, float g, float bl, double lx, double ly, double lz) {
            if (clipped(r, g, bl)) return;
            float L = luminance(r, g, bl);
            if (L > DARK) add(i, 1, L, lx, ly, lz);
        }

        /** The weight of an observation against the current fit of pixel i. */
        double weight(int i, float r, float g0, float bl, double lx, double ly, double lz, double cutoff) {
            if (clipped(r, g0, bl)) return 0;
            double gx = g[3 * i], gy = g[3 * i + 1], gz = g[3 * i + 2];
            double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
            double p = gx * lx + gy * ly + gz * lz;
            if (!(rho > 0) || p < MIN_COS * rho) return 0;
            double e = (luminance(r, g0, bl) - p) / (SCALE_REL * rho + SCALE_ABS);
            return tukey(e, cutoff);
        }

        void addReweighted(int i, float r, float g0, float bl, double lx, double ly, double lz, double cutoff) {
            if (!valid[i]) {
                addFirst(i, r, g0, bl, lx, ly, lz);   // the previous fit failed here: try again from scratch
                return;
            }
            add(i, weight(i, r, g0, bl, lx, ly, lz, cutoff), luminance(r, g0, bl), lx, ly, lz);
        }

        /** m: Σw s², Σw, ΣwL², ΣwLs, -, -; b: Σw I_c s, with s = n·l on the final normal. */
        void addFinal(int i, float r, float g0, float bl, double lx, double ly, double lz, double cutoff) {
            double gx = g[3 * i], gy = g[3 * i + 1], gz = g[3 * i + 2];
            double rho = Math.sqrt(gx * gx + gy * gy + gz * gz);
            double wt, s;
            if (valid[i] && rho > 0) {
                wt = weight(i, r, g0, bl, lx, ly, lz, cutoff);
                s = (gx * lx + gy * ly + gz * lz) / rho;
            } else {
                wt = clipped(r, g0, bl) ? 0 : 1;   // nothing fitted: an albedo for a flat pixel, to show something
                s = lz;
            }
            if (wt <= 0) return;
            double L = luminance(r, g0, bl);
            int o = 6 * i;
            m[o] += wt * s * s;
            m[o + 1] += wt;
            m[o + 2] += wt * L * L;
            m[o + 3] += wt * L * s;
            b[3 * i] += wt * r * s; b[3 * i + 1] += wt * g0 * s; b[3 * i + 2] += wt * bl * s;
        }

        private static boolean clipped(float r, float g, float b) {
            return r >= SATURATED || g >= SATURATED || b >= SATURATED;
        }

        /** g = m⁻¹ b where at least 3 observations carry weight and the lights they came from are spread. */
        void solve(boolean lastFit, double fullSpread) {
            IntStream range = IntStream.range(0, n);
            (n > 65536 ? range.parallel() : range).forEach(i -> {
                int o = 6 * i;
                double a = m[o], bb = m[o + 1], c = m[o + 2], d = m[o + 3], e = m[o + 4], f = m[o + 5];
                double trace = a + d + f;   // Σw, the lights being unit vectors
                double[] out = SOLVED.get();
                boolean ok = trace >= 3 && Sym3.solve(a, bb, c, d, e, f, b[3 * i], b[3 * i + 1], b[3 * i + 2], 1e-9 * trace * trace * trace, out)
                        && out[2] > 0;
                valid[i] = ok;
                if (ok) {
                    g[3 * i] = (float) out[0]; g[3 * i + 1] = (float) out[1]; g[3 * i + 2] = (float) out[2];
                }
                if (lastFit) cond[i] = ok ? (float) Math.min(1, Sym3.smallestEigenvalue(a, bb, c, d, e, f) / trace / fullSpread) : 0;
            });
        }

        private static final ThreadLocal<double[]> SOLVED = ThreadLocal.withInitial(() -> new double[3]);

        /** Writes pixel i of the accumulators to pixel {@code offset + i} of the maps. */
        void result(int offset, float[] normals, float[] albedo, float[] confidence, boolean[] excluded) {
            IntStream range = IntStream.range(0, n);
            (n > 65536 ? range.parallel() : range).forEach(i -> {
                int p = offset + i;
                int o = 6 * i;
                double ss = m[o], sw = m[o + 1], sll = m[o + 2], sls = m[o + 3];
                boolean fitted = valid[i] && (excluded == null || !excluded[p]);
                if (fitted) {
                    double gx = g[3 * i], gy = g[3 * i + 1], gz = g[3 * i + 2];
                    double len = Math.sqrt(gx * gx + gy * gy + gz * gz);
                    normals[3 * p] = (float) (gx / len); normals[3 * p + 1] = (float) (gy / len); normals[3 * p + 2] = (float) (gz / len);
                } else {
                    normals[3 * p + 2] = 1;
                }
                if (ss > 0) for (int c = 0; c < 3; c++) albedo[3 * p + c] = (float) Math.max(0, b[3 * i + c] / ss);
                if (fitted && sw >= 3 && ss > 0) confidence[p] = (float) confidence(ss, sw, sll, sls, cond[i]);
            });
        }
    }
}
