package org.treps.render;

import java.awt.image.BufferedImage;

/**
 * Structural similarity (Wang, Bovik, Sheikh and Simoncelli 2004) of two images' luminance: the mean over the image of
 * the SSIM index in 11x11 Gaussian windows (sigma 1.5), K1 = 0.01, K2 = 0.03, L = 255, as the paper's reference code
 * computes it; windows lie wholly inside the image ("valid"), so no edge rule leaks in. Luminance is Rec. 601 luma of
 * the sRGB values, 0..255. 1 means identical; noise, blur and shifts lower it. Neither image is modified.
 */
public final class Ssim {
    static final int RADIUS = 5;
    static final double SIGMA = 1.5, C1 = sq(0.01 * 255), C2 = sq(0.03 * 255);

    private Ssim() {}

    /** Mean SSIM of {@code a} and {@code b}, which must have the same size, at least 11x11. */
    public static double of(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight())
            throw new IllegalArgumentException("SSIM needs images of one size, got " + a.getWidth() + "x" + a.getHeight() + " and "
                    + b.getWidth() + "x" + b.getHeight());
        return of(luma(a), luma(b), a.getWidth(), a.getHeight());
    }

    /** Mean SSIM of two {@code w x h} luminance planes (row-major, 0..255). */
    public static double of(double[] x, double[] y, int w, int h) {
        int side = 2 * RADIUS + 1;
        if (w < side || h < side) throw new IllegalArgumentException("SSIM needs at least " + side + "x" + side + " pixels, got " + w + "x" + h);
        double[] xx = new double[x.length], yy = new double[x.length], xy = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            xx[i] = x[i] * x[i];
            yy[i] = y[i] * y[i];
            xy[i] = x[i] * y[i];
        }
        double[] k = kernel();
        double[] mx = blur(x, w, h, k), my = blur(y, w, h, k), sxx = blur(xx, w, h, k), syy = blur(yy, w, h, k), sxy = blur(xy, w, h, k);
        double sum = 0;
        for (int i = 0; i < mx.length; i++) {
            double ux = mx[i], uy = my[i];
            double vx = sxx[i] - ux * ux, vy = syy[i] - uy * uy, cov = sxy[i] - ux * uy;
            sum += (2 * ux * uy + C1) * (2 * cov + C2) / ((ux * ux + uy * uy + C1) * (vx + vy + C2));
        }
        return sum / mx.length;
    }

    /** Rec. 601 luma of each pixel, 0..255 (alpha ignored). */
    public static double[] luma(BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        int[] rgb = image.getRGB(0, 0, w, h, null, 0, w);
        double[] out = new double[rgb.length];
        for (int i = 0; i < rgb.length; i++) {
            int p = rgb[i];
            out[i] = 0.299 * (p >> 16 & 0xff) + 0.587 * (p >> 8 & 0xff) + 0.114 * (p & 0xff);
        }
        return out;
    }

    /** The normalised 11-tap Gaussian; a 2-D window is its outer product. */
    private static double[] kernel() {
        double[] k = new double[2 * RADIUS + 1];
        double total = 0;
        for (int i = -RADIUS; i <= RADIUS; i++) total += k[i + RADIUS] = Math.exp(-i * i / (2 * SIGMA * SIGMA));
        for (int i = 0; i < k.length; i++) k[i] /= total;
        return k;
    }

    /** The separable Gaussian window mean of {@code v} at each valid centre: (w - 10) x (h - 10) values. */
    private static double[] blur(double[] v, int w, int h, double[] k) {
        int vw = w - 2 * RADIUS, vh = h - 2 * RADIUS;
        double[] rows = new double[vw * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < vw; x++) {
                double s = 0;
                for (int t = 0; t < k.length; t++) s += k[t] * v[y * w + x + t];
                rows[y * vw + x] = s;
            }
        double[] out = new double[vw * vh];
        for (int y = 0; y < vh; y++)
            for (int x = 0; x < vw; x++) {
                double s = 0;
                for (int t = 0; t < k.length; t++) s += k[t] * rows[(y + t) * vw + x];
                out[y * vw + x] = s;
            }
        return out;
    }

    private static double sq(double v) { return v * v; }
}
