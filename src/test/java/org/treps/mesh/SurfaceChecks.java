package org.treps.mesh;

import org.treps.model.HeightMap;

/** An independent check of a triangulated surface against the map: the plane of the triangle holding each pixel centre. */
public final class SurfaceChecks {
    private SurfaceChecks() {}

    /**
     * The largest |surface z - map height| over all pixel centres, z from {@code x, y, z} (pixel units, y up)
     * and {@code triangles}; NaN when some pixel centre lies in no triangle.
     */
    public static double maxErrorAtPixelCentres(HeightMap map, double[] x, double[] y, double[] z, int[] triangles) {
        int w = map.width(), h = map.height();
        double[] worst = new double[w * h];
        java.util.Arrays.fill(worst, Double.NaN);
        for (int t = 0; t < triangles.length; t += 3) {
            int a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
            double minX = Math.min(x[a], Math.min(x[b], x[c])), maxX = Math.max(x[a], Math.max(x[b], x[c]));
            double minY = Math.min(y[a], Math.min(y[b], y[c])), maxY = Math.max(y[a], Math.max(y[b], y[c]));
            double det = (x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a]);
            for (int r = Math.max(0, (int) Math.floor(h - maxY - 0.5)); r < h; r++) {
                double py = h - r - 0.5;
                if (py < minY - 1e-9) break;
                if (py > maxY + 1e-9) continue;
                for (int col = Math.max(0, (int) Math.floor(minX - 0.5)); col < w; col++) {
                    double px = col + 0.5;
                    if (px > maxX + 1e-9) break;
                    double l1 = ((x[c] - x[b]) * (py - y[b]) - (y[c] - y[b]) * (px - x[b])) / det;
                    double l2 = ((x[a] - x[c]) * (py - y[c]) - (y[a] - y[c]) * (px - x[c])) / det;
                    double l3 = 1 - l1 - l2;
                    double eps = 1e-7;
                    if (l1 < -eps || l2 < -eps || l3 < -eps) continue;
                    double zs = l1 * z[a] + l2 * z[b] + l3 * z[c];
                    double e = Math.abs(zs - map.get(col, r));
                    int i = r * w + col;
                    worst[i] = Double.isNaN(worst[i]) ? e : Math.max(worst[i], e);
                }
            }
        }
        double max = 0;
        for (double e : worst) {
            if (Double.isNaN(e)) return Double.NaN;
            max = Math.max(max, e);
        }
        return max;
    }

    public static double[] toDouble(float[] v) {
        double[] d = new double[v.length];
        for (int i = 0; i < v.length; i++) d[i] = v[i];
        return d;
    }
}
