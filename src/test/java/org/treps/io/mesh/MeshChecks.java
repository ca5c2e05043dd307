package org.treps.io.mesh;

import java.util.HashMap;
import java.util.Map;

/** Checks on a triangle soup: closed and manifold with one winding, its volume, its bounds, its top surface. */
final class MeshChecks {
    private MeshChecks() {}

    /**
     * Null when every edge, once corners with equal coordinates are merged, is used by exactly two
     * triangles in opposite directions (closed, no T-junctions, one winding) and no triangle is degenerate;
     * else what is wrong.
     */
    static String closedProblem(TriangleSoup s) {
        Map<String, Integer> ids = new HashMap<>();
        int[] v = new int[3 * s.triangles()];
        float[] c = s.corners();
        for (int k = 0; k < v.length; k++) {
            String key = Float.floatToIntBits(c[3 * k]) + ":" + Float.floatToIntBits(c[3 * k + 1]) + ":" + Float.floatToIntBits(c[3 * k + 2]);
            v[k] = ids.computeIfAbsent(key, x -> ids.size());
        }
        Map<Long, Integer> directed = new HashMap<>();
        for (int t = 0; t < s.triangles(); t++) {
            int a = v[3 * t], b = v[3 * t + 1], d = v[3 * t + 2];
            if (a == b || b == d || d == a) return "triangle " + t + " has two equal corners";
            for (long e : new long[] {edge(a, b), edge(b, d), edge(d, a)})
                if (directed.merge(e, 1, Integer::sum) > 1) return "a directed edge is used twice (winding flips or more than two faces meet), triangle " + t;
        }
        for (long e : directed.keySet()) {
            long reverse = edge((int) (e & 0xffffffffL), (int) (e >>> 32));
            if (!directed.containsKey(reverse)) return "an edge has one triangle (a hole or a T-junction): " + (e >>> 32) + "-" + (e & 0xffffffffL);
        }
        return null;
    }

    private static long edge(int from, int to) { return (long) from << 32 | (to & 0xffffffffL); }

    /** The enclosed volume (divergence theorem); positive for outward-facing triangles. */
    static double volume(TriangleSoup s) {
        float[] c = s.corners();
        double v = 0;
        for (int i = 0; i < c.length; i += 9) {
            double ax = c[i], ay = c[i + 1], az = c[i + 2], bx = c[i + 3], by = c[i + 4], bz = c[i + 5], cx = c[i + 6], cy = c[i + 7], cz = c[i + 8];
            v += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
        }
        return v / 6;
    }

    /** min x, y, z then max x, y, z. */
    static double[] bounds(TriangleSoup s) {
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        float[] c = s.corners();
        for (int i = 0; i < c.length; i++) {
            b[i % 3] = Math.min(b[i % 3], c[i]);
            b[3 + i % 3] = Math.max(b[3 + i % 3], c[i]);
        }
        return b;
    }

    /** The triangles facing up (the top surface), in pixel units: x, y scaled by pixels per mm, z as given. */
    static double[][] top(TriangleSoup s, double pixelsPerMm) {
        float[] c = s.corners();
        int n = 0;
        boolean[] up = new boolean[s.triangles()];
        for (int t = 0; t < s.triangles(); t++) {
            int i = 9 * t;
            double nz = (c[i + 3] - c[i]) * (c[i + 7] - c[i + 1]) - (c[i + 4] - c[i + 1]) * (c[i + 6] - c[i]);
            up[t] = nz > 0 && c[i + 2] > 0 && c[i + 5] > 0 && c[i + 8] > 0;
            if (up[t]) n++;
        }
        double[] x = new double[3 * n], y = new double[3 * n], z = new double[3 * n];
        int k = 0;
        for (int t = 0; t < s.triangles(); t++) {
            if (!up[t]) continue;
            for (int j = 0; j < 3; j++, k++) {
                x[k] = c[9 * t + 3 * j] * pixelsPerMm;
                y[k] = c[9 * t + 3 * j + 1] * pixelsPerMm;
                z[k] = c[9 * t + 3 * j + 2];
            }
        }
        return new double[][] {x, y, z};
    }
}
