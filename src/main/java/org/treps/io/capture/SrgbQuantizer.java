package org.treps.io.capture;

/**
 * Linear light to n-bit sRGB codes, {@code round(srgb(v) * max)}, without a power a sample: the code is the number of
 * its thresholds (the linear values where the rounding steps up) at or below v, found from a table of where each bin
 * of v starts. Writing a capture's albedo called {@code Math.pow} 9.4 million times for 2048x1536.
 */
final class SrgbQuantizer {
    private final int max;
    private final double[] thresholds;
    private final int bins;
    private final int[] start;

    /** @param bits 8 or 16 */
    SrgbQuantizer(int bits) {
        max = (1 << bits) - 1;
        thresholds = new double[max];
        for (int q = 0; q < max; q++) thresholds[q] = LinearPhotos.srgbToLinear((q + 0.5) / max);
        // bins fine enough that few thresholds share one, even near black where sRGB is steepest (12.92)
        bins = 16 * (max + 1);
        start = new int[bins + 1];
        for (int b = 0, q = 0; b <= bins; b++) {
            while (q < max && thresholds[q] < (double) b / bins) q++;
            start[b] = q;
        }
    }

    /** The code of linear value v (clipped to 0..1). */
    int code(float v) {
        if (!(v > 0)) return 0;
        if (v >= 1) return max;
        int q = start[(int) (v * bins)];
        while (q < max && v >= thresholds[q]) q++;
        return q;
    }
}
