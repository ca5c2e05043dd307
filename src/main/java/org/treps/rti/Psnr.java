package org.treps.rti;

import org.treps.model.RgbaImage;

/** Peak signal-to-noise ratio of 8-bit RGB images, the figure RTI fits are judged by. */
public final class Psnr {
    private Psnr() {}

    /** 10·log10(255² / MSE) over all pixels and the three channels; infinite for identical images. */
    public static double of(RgbaImage expected, RgbaImage actual) {
        if (expected.width() != actual.width() || expected.height() != actual.height())
            throw new IllegalArgumentException("sizes differ: " + expected + " and " + actual);
        int[] a = expected.pixels(), b = actual.pixels();
        double sum = 0;
        for (int i = 0; i < a.length; i++)
            for (int shift = 0; shift <= 16; shift += 8) {
                int d = (a[i] >> shift & 0xff) - (b[i] >> shift & 0xff);
                sum += d * d;
            }
        double mse = sum / (3.0 * a.length);
        return mse == 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(255.0 * 255.0 / mse);
    }

    static int pack(double r, double g, double b) {
        return 0xff000000 | toByte(r) << 16 | toByte(g) << 8 | toByte(b);
    }

    static int toByte(double c) { return (int) Math.round(Math.max(0, Math.min(1, c)) * 255); }
}
