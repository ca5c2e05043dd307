package org.treps.compose.relief;

import java.util.Arrays;
import java.util.stream.IntStream;
import org.treps.model.HeightMap;

/**
 * Bakes a {@link HorizonMap} in time linear in the texels. For each azimuth every image line in that direction is
 * swept once from its far end while an upper convex hull of the heights already passed is kept on a stack: the
 * horizon of a texel is the tangent from it to that hull, and a hull point under the line from a nearer texel to a
 * farther hull point can never be anyone's horizon again, so it is popped (amortised O(1) per texel).
 * <p>
 * Memory order decides the speed: a column or diagonal walked texel by texel misses the cache at every step (the
 * first version took 32 s wall for 4096² on the loaded build box), so lines that cross rows advance together, one row at a time, each with its
 * own small hull stack; rows are then read in order. The eight azimuths run as independent tasks (one byte plane
 * each) and are packed into the two ARGB words at the end.
 */
public final class HorizonBaker {
    private HorizonBaker() {}

    /** The horizons of {@code heights} (not modified) when a height of 1 stands {@code depthPx} pixels. */
    public static HorizonMap bake(HeightMap heights, double depthPx) {
        if (!(depthPx >= 0 && Double.isFinite(depthPx))) throw new IllegalArgumentException("depth must be 0 or more pixels, was " + depthPx);
        int w = heights.width(), h = heights.height();
        float[] d = heights.data();
        byte[][] planes = new byte[HorizonMap.DIRECTIONS][];
        IntStream.range(0, HorizonMap.DIRECTIONS).parallel().forEach(k -> planes[k] = azimuth(d, w, h, depthPx, k));
        int[] low = new int[w * h], high = new int[w * h];
        float[] open = new float[w * h];
        IntStream.range(0, h).parallel().forEach(y -> {
            for (int i = y * w, end = i + w; i < end; i++) {
                int lo = 0, hi = 0;
                double sum = 0;
                for (int k = 0; k < HorizonMap.DIRECTIONS; k++) {
                    int b = planes[k][i] & 0xff;
                    if (k < 4) lo |= b << HorizonMap.SHIFTS[k]; else hi |= b << HorizonMap.SHIFTS[k - 4];
                    double s = b / 255.0;
                    sum += s * s;
                }
                low[i] = lo;
                high[i] = hi;
                open[i] = (float) (1 - sum / HorizonMap.DIRECTIONS);
            }
        });
        return new HorizonMap(w, h, depthPx, low, high, open);
    }

    /** One azimuth's horizons as encoded bytes, row-major. Heights are measured in steps along the line. */
    private static byte[] azimuth(float[] d, int w, int h, double depthPx, int k) {
        byte[] out = new byte[w * h];
        HorizonSweep sweep = new HorizonSweep(w, h, depthPx, k);
        for (int r = 0; r < h; r++) {
            int y = sweep.row();
            sweep.next(d, y * w, out, y * w);
        }
        return out;
    }

    /** The upper convex hull of the points (t, z) already passed on one line, nearest last. */
    static final class Hull {
        private double[] t = new double[8], z = new double[8];
        private int top = -1;

        void clear() { top = -1; }

        /** The encoded horizon of a point at {@code pt} (smaller than every t so far) and height {@code pz}; then adds it. */
        byte add(double pt, double pz) {
            // pop hull points that lie under the line from this point to the one beneath them on the stack
            while (top >= 1 && (z[top] - pz) * (t[top - 1] - pt) <= (z[top - 1] - pz) * (t[top] - pt)) top--;
            double sine = 0;
            if (top >= 0) {
                double rise = z[top] - pz, run = t[top] - pt;
                if (rise > 0) sine = rise / Math.sqrt(rise * rise + run * run);
            }
            if (++top == t.length) {
                t = Arrays.copyOf(t, 2 * top);
                z = Arrays.copyOf(z, 2 * top);
            }
            t[top] = pt;
            z[top] = pz;
            return (byte) HorizonMap.encode(sine);
        }
    }
}
