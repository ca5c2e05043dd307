package org.treps.robustness;

import java.util.Locale;
import org.treps.model.RgbaImage;

/** Graded image comparison: a few pixels may differ a little (GPU rounding), none by much. */
final class Images {
    private Images() {}

    /** Null when at most {@code share} of the pixels differ by more than {@code small} and none by more than {@code large}; else why not. */
    static String problem(RgbaImage expected, RgbaImage actual, int small, double share, int large) {
        if (expected.width() != actual.width() || expected.height() != actual.height())
            return "size " + actual.width() + "x" + actual.height() + ", expected " + expected.width() + "x" + expected.height();
        int[] e = expected.pixels(), a = actual.pixels();
        int over = 0, worst = 0;
        for (int i = 0; i < e.length; i++) {
            int d = 0;
            for (int shift = 0; shift <= 16; shift += 8) d = Math.max(d, Math.abs((e[i] >> shift & 0xFF) - (a[i] >> shift & 0xFF)));
            if (d > small) over++;
            worst = Math.max(worst, d);
        }
        if (worst > large || over > share * e.length)
            return String.format(Locale.ROOT, "%d pixels differ by more than %d, worst %d", over, small, worst);
        return null;
    }
}
