package org.treps.rti;

import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Function;
import java.util.stream.IntStream;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/**
 * Per-pixel least-squares fit of an RTI basis to images of one surface under known directional lights.
 * Every pixel sees the same lights, so the normal equations share one matrix: its pseudo-inverse P
 * (terms × lights) is computed once and a pixel's coefficients are P times its N values. That sum is
 * accumulated one image at a time, so the N images are never all in memory.
 */
public final class RtiFit {
    /** How colour is stored beside the basis. */
    public enum Colour {
        /** One luminance function times a per-pixel colour (PTM_FORMAT_LRGB; Relight "lrgb"). */
        LRGB,
        /** A function per channel (Relight "rgb"). */
        RGB
    }

    /**
     * A fitted surface. {@code planes} are w·h floats each, top row first, in Relight's plane order: for LRGB
     * planes 0–2 are the colour (0..1, the brightest channel 1 where lit) and 3.. the luminance coefficients;
     * for RGB plane 3k+c is coefficient k of channel c. Values are in 0..1 image units.
     */
    public record Result(RtiBasis basis, Colour colour, int width, int height, float[][] planes) {
        public int coefficientPlanes() { return colour == Colour.LRGB ? basis.terms() : 3 * basis.terms(); }

        /** The fit relit by the directional light {@code light} (white), as an 8-bit image. */
        public RgbaImage relight(Light light) {
            double[] w = basis.weights(light.x(), light.y(), light.z());
            int n = width * height;
            int[] out = new int[n];
            IntStream.range(0, height).parallel().forEach(y -> {
                for (int i = y * width; i < (y + 1) * width; i++) {
                    double r = 0, g = 0, b = 0;
                    if (colour == Colour.LRGB) {
                        double l = 0;
                        for (int k = 0; k < w.length; k++) l += w[k] * planes[3 + k][i];
                        r = l * planes[0][i];
                        g = l * planes[1][i];
                        b = l * planes[2][i];
                    } else {
                        for (int k = 0; k < w.length; k++) {
                            r += w[k] * planes[3 * k][i];
                            g += w[k] * planes[3 * k + 1][i];
                            b += w[k] * planes[3 * k + 2][i];
                        }
                    }
                    out[i] = Psnr.pack(r, g, b);
                }
            });
            return new RgbaImage(width, height, out);
        }
    }

    private RtiFit() {}

    /** The images to fit, a row at a time. */
    public interface Rows {
        int width();

        int height();

        /** Row {@code y} (ARGB, {@link #width()} long) of the image under light number {@code light}. */
        void row(int light, int y, int[] out);
    }

    /**
     * Fits {@code basis} to the images {@code render} gives for each of {@code lights} (directional). Keeps all
     * the images in memory; for small ones (tests) and for images that exist only whole.
     */
    public static Result fit(RtiBasis basis, Colour colour, List<Light> lights, Function<Light, RgbaImage> render) {
        List<RgbaImage> images = lights.stream().map(render).toList();
        RgbaImage first = images.get(0);
        for (int j = 1; j < images.size(); j++)
            if (images.get(j).width() != first.width() || images.get(j).height() != first.height())
                throw new IllegalArgumentException("image " + j + " is " + images.get(j).width() + "x" + images.get(j).height()
                        + ", the first was " + first.width() + "x" + first.height());
        return fit(basis, colour, lights, new Rows() {
            @Override public int width() { return first.width(); }
            @Override public int height() { return first.height(); }
            @Override public void row(int light, int y, int[] out) {
                System.arraycopy(images.get(light).pixels(), y * first.width(), out, 0, first.width());
            }
        });
    }

    /**
     * Fits {@code basis} to the images {@code rows} gives for each of {@code lights} (directional). Works row by
     * row, all lights for one row before the next, so the row's coefficient planes stay in cache.
     */
    public static Result fit(RtiBasis basis, Colour colour, List<Light> lights, Rows rows) {
        return fit(basis, colour, lights, rows, Progress.NONE);
    }

    /** As {@link #fit(RtiBasis, Colour, List, Rows)}; {@code progress} hears rows done of all (the images are lit as it goes). */
    public static Result fit(RtiBasis basis, Colour colour, List<Light> lights, Rows rows, Progress progress) {
        double[][] p = pseudoInverse(basis, lights);
        int terms = basis.terms(), w = rows.width(), h = rows.height();
        Result result = new Result(basis, colour, w, h, new float[colour == Colour.LRGB ? 3 + terms : 3 * terms][w * h]);
        float[][] pj = new float[lights.size()][terms];
        for (int j = 0; j < lights.size(); j++)
            for (int k = 0; k < terms; k++) pj[j][k] = (float) p[k][j];
        AtomicLong done = new AtomicLong();
        IntStream.range(0, h).parallel().forEach(y -> {
            int[] argb = new int[w];
            float[] red = new float[w], green = new float[w], blue = new float[w], lum = new float[w], sumLL = new float[w];
            for (int j = 0; j < lights.size(); j++) {
                rows.row(j, y, argb);
                for (int x = 0; x < w; x++) {
                    int c = argb[x];
                    red[x] = (c >> 16 & 0xff) / 255f;
                    green[x] = (c >> 8 & 0xff) / 255f;
                    blue[x] = (c & 0xff) / 255f;
                    // luminance = the brightest channel, so the colour plane uses all of its 8 bits
                    lum[x] = Math.max(red[x], Math.max(green[x], blue[x]));
                }
                accumulate(result, y * w, pj[j], red, green, blue, lum, sumLL);
            }
            if (colour == Colour.LRGB) finishColour(result, y * w, sumLL);
            progress.update(done.incrementAndGet(), h);
        });
        return result;
    }

    /** Adds one image row's share to the row's coefficient sums, one plane at a time: loops the JIT vectorises. */
    private static void accumulate(Result r, int from, float[] pj, float[] red, float[] green, float[] blue, float[] lum, float[] sumLL) {
        float[][] planes = r.planes();
        int terms = pj.length;
        if (r.colour() == Colour.LRGB) {
            for (int k = 0; k < terms; k++) addScaled(planes[3 + k], from, lum, pj[k]);
            multiplyAdd(planes[0], from, red, lum);
            multiplyAdd(planes[1], from, green, lum);
            multiplyAdd(planes[2], from, blue, lum);
            multiplyAdd(sumLL, 0, lum, lum);
        } else {
            for (int k = 0; k < terms; k++) {
                addScaled(planes[3 * k], from, red, pj[k]);
                addScaled(planes[3 * k + 1], from, green, pj[k]);
                addScaled(planes[3 * k + 2], from, blue, pj[k]);
            }
        }
    }

    private static void addScaled(float[] plane, int from, float[] v, float f) {
        for (int x = 0; x < v.length; x++) plane[from + x] += f * v[x];
    }

    private static void multiplyAdd(float[] plane, int from, float[] a, float[] b) {
        for (int x = 0; x < a.length; x++) plane[from + x] += a[x] * b[x];
    }

    /** The colour that, times the luminances, best matches the images: sum(I·L) / sum(L²) per channel. */
    private static void finishColour(Result r, int from, float[] sumLL) {
        float[][] planes = r.planes();
        for (int x = 0; x < sumLL.length; x++)
            for (int c = 0; c < 3; c++)
                planes[c][from + x] = sumLL[x] > 0 ? Math.min(1f, planes[c][from + x] / sumLL[x]) : 0f;
    }

    /** (AᵀA)⁻¹Aᵀ for the design matrix A whose row j is the basis at light j. */
    static double[][] pseudoInverse(RtiBasis basis, List<Light> lights) {
        int k = basis.terms(), n = lights.size();
        if (n < k) throw new IllegalArgumentException("need at least " + k + " lights for " + basis + ", got " + n);
        double[][] a = new double[n][];
        for (int j = 0; j < n; j++) {
            Light l = lights.get(j);
            if (!l.directional()) throw new IllegalArgumentException("RTI lights are directional; light " + j + " is a point");
            a[j] = basis.weights(l.x(), l.y(), l.z());
        }
        double[][] ata = new double[k][k];
        for (double[] row : a)
            for (int r = 0; r < k; r++)
                for (int c = 0; c < k; c++) ata[r][c] += row[r] * row[c];
        double[][] inv = invert(ata);
        double[][] p = new double[k][n];
        for (int r = 0; r < k; r++)
            for (int j = 0; j < n; j++) {
                double s = 0;
                for (int c = 0; c < k; c++) s += inv[r][c] * a[j][c];
                p[r][j] = s;
            }
        return p;
    }

    /** Gauss-Jordan with partial pivoting; the matrix is small (at most 9×9) and symmetric positive definite. */
    private static double[][] invert(double[][] m) {
        int k = m.length;
        double[][] a = new double[k][2 * k];
        for (int r = 0; r < k; r++) {
            System.arraycopy(m[r], 0, a[r], 0, k);
            a[r][k + r] = 1;
        }
        for (int col = 0; col < k; col++) {
            int pivot = col;
            for (int r = col + 1; r < k; r++) if (Math.abs(a[r][col]) > Math.abs(a[pivot][col])) pivot = r;
            if (Math.abs(a[pivot][col]) < 1e-10)
                throw new IllegalArgumentException("the light directions do not determine the fit (all on one ring or line?)");
            double[] t = a[col]; a[col] = a[pivot]; a[pivot] = t;
            double d = a[col][col];
            for (int c = 0; c < 2 * k; c++) a[col][c] /= d;
            for (int r = 0; r < k; r++) {
                if (r == col) continue;
                double f = a[r][col];
                if (f != 0) for (int c = 0; c < 2 * k; c++) a[r][c] -= f * a[col][c];
            }
        }
        double[][] inv = new double[k][k];
        for (int r = 0; r < k; r++) System.arraycopy(a[r], k, inv[r], 0, k);
        return inv;
    }
}
