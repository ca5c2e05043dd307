package org.treps.compose.relief;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import org.treps.model.HeightMap;

/**
 * Bakes a {@link HorizonMap} in time linear in the texels: for each azimuth, every image line in that direction
 * is swept once from its far end while an upper convex hull of the heights already passed is kept on a stack
 * (the horizon of a texel is the tangent from it to that hull; a hull point under the line from a nearer texel to
 * a farther hull point can never be anyone's horizon again, so it is popped). Lines run in parallel; azimuths
 * one after another, so each texel's words are written by one thread at a time. Horizons reach to the image edge,
 * with nothing beyond it.
 */
public final class HorizonBaker {
    private HorizonBaker() {}

    /** The horizons of {@code heights} (not modified) when a height of 1 stands {@code depthPx} pixels. */
    public static HorizonMap bake(HeightMap heights, double depthPx) {
        if (!(depthPx >= 0 && Double.isFinite(depthPx))) throw new IllegalArgumentException("depth must be 0 or more pixels, was " + depthPx);
        int w = heights.width(), h = heights.height();
        int[] low = new int[w * h], high = new int[w * h];
        float[] sum = new float[w * h];
        float[] d = heights.data();
        for (int k = 0; k < HorizonMap.DIRECTIONS; k++) {
            int dx = HorizonMap.STEPS[k][0], dy = HorizonMap.STEPS[k][1];
            double stepLength = Math.hypot(dx, dy);
            int[] words = k < 4 ? low : high;
            int shift = HorizonMap.SHIFTS[k % 4];
            int[] ends = lineEnds(w, h, dx, dy);
            int longest = Math.max(w, h);
            IntStream.range(0, ends.length).parallel().forEach(new java.util.function.IntConsumer() {
                // one hull per worker thread, reused line after line
                final ThreadLocal<double[][]> hull = ThreadLocal.withInitial(() -> new double[][] {new double[longest], new double[longest]});

                @Override public void accept(int line) {
                    double[][] stack = hull.get();
                    sweep(d, w, h, ends[line] % w, ends[line] / w, dx, dy, depthPx / stepLength, stack[0], stack[1], words, shift, sum);
                }
            });
        }
        for (int i = 0; i < sum.length; i++) sum[i] = 1 - sum[i] / HorizonMap.DIRECTIONS;
        return new HorizonMap(w, h, depthPx, low, high, sum);
    }

    /**
     * One line, walked backwards from its end texel ({@code x}, {@code y}). Distances are in steps along the line and
     * heights in steps too ({@code scale} = depth / step length), so the slope needs no further scaling.
     */
    private static void sweep(float[] d, int w, int h, int x, int y, int dx, int dy, double scale,
                              double[] hullT, double[] hullZ, int[] words, int shift, float[] sum) {
        int top = -1;
        for (int t = 0; x >= 0 && y >= 0 && x < w && y < h; t--, x -= dx, y -= dy) {
            int i = y * w + x;
            double z = d[i] * scale;
            // pop hull points that lie under the line from this texel to the one beneath them on the stack
            while (top >= 1 && (hullZ[top] - z) * (hullT[top - 1] - t) <= (hullZ[top - 1] - z) * (hullT[top] - t)) top--;
            double sine = 0;
            if (top >= 0) {
                double rise = hullZ[top] - z, run = hullT[top] - t;
                if (rise > 0) sine = rise / Math.sqrt(rise * rise + run * run);
            }
            words[i] |= HorizonMap.encode(sine) << shift;
            sum[i] += (float) sine;
            top++;
            hullT[top] = t;
            hullZ[top] = z;
        }
    }

    /** Texels whose next step in (dx, dy) leaves the image: where each line of that direction ends, once each. */
    static int[] lineEnds(int w, int h, int dx, int dy) {
        List<Integer> ends = new ArrayList<>();
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                boolean edge = (dx > 0 && x == w - 1) || (dx < 0 && x == 0) || (dy > 0 && y == h - 1) || (dy < 0 && y == 0);
                if (edge) ends.add(y * w + x);
                else if (x > 0 && x < w - 1 && y > 0 && y < h - 1) x = w - 2;   // skip the interior of the row
            }
        return ends.stream().mapToInt(Integer::intValue).toArray();
    }
}
