package org.treps.compose.colour;

/**
 * {@link Srgb#level} without a {@code pow}: the 255 linear values where the 8-bit level steps up, found once by
 * bisection on {@code Srgb.level} itself, and a grid of {@value #CELLS} cells over 0..1 fine enough that no cell holds
 * two steps, so a value's level is its cell's first level plus one comparison. The level only grows with the linear
 * value (the curve is increasing and {@code Math.pow} is semi-monotonic), so the result is Srgb.level's, bit for bit
 * (SrgbLevelTableTest), at a fraction of the cost in RTI's 48 dome images of a capture.
 */
public final class SrgbLevelTable {
    /** The steps lie at least 1/(255·12.92) apart (the curve's steepest, linear toe); a cell is narrower than that. */
    static final int CELLS = 4096;
    /** STEP[k], k = 1..255: the smallest double whose level is at least k; STEP[256] beyond every value. */
    private static final double[] STEP = new double[257];
    /** the level at cell i's start i/CELLS, and the step above it */
    private static final int[] FIRST = new int[CELLS];
    private static final double[] NEXT = new double[CELLS];

    static {
        for (int k = 1; k < 256; k++) {
            double below = 0, at = 1;   // level(below) < k <= level(at)
            while (true) {
                double mid = below + (at - below) / 2;
                if (mid <= below || mid >= at) break;   // adjacent doubles: at is the step
                if (Srgb.level(mid) >= k) at = mid; else below = mid;
            }
            STEP[k] = at;
        }
        STEP[256] = Double.POSITIVE_INFINITY;
        for (int i = 0, k = 0; i < CELLS; i++) {
            double start = (double) i / CELLS;
            while (k < 255 && STEP[k + 1] <= start) k++;
            FIRST[i] = k;
            NEXT[i] = STEP[k + 1];
            if (k < 255 && STEP[k + 2] < (double) (i + 1) / CELLS) throw new IllegalStateException("two sRGB steps in cell " + i);
        }
    }

    private SrgbLevelTable() {}

    /** The nearest 8-bit level of linear light {@code v} (clamped to 0..1), as {@link Srgb#level}. */
    public static int level(double v) {
        if (!(v > 0)) return 0;
        if (v >= 1) return 255;
        int i = (int) (v * CELLS);   // exact: CELLS is a power of two
        return v >= NEXT[i] ? FIRST[i] + 1 : FIRST[i];
    }

    /** The smallest linear value whose level is at least {@code k} (1..255). */
    static double step(int k) { return STEP[k]; }
}
