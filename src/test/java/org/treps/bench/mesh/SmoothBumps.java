package org.treps.bench.mesh;

import java.nio.file.Path;
import java.util.Random;
import org.treps.io.maps.HeightMapFiles;
import org.treps.model.HeightMap;

/**
 * A smooth relief of a few broad bumps: three seeded plane waves of a quarter to half the canvas's size
 * crossing one another, scaled to 0..1. Its curvature is gentle everywhere, so a 64 px tile is nearly a
 * plane while one global greedy run still spends some 4,600 triangles on it at E = 0.005: the map on which
 * tiles of a fixed size cost the most triangles against the global run. The waves scale with the map, so a
 * 1024² test and the 4096² benchmark mesh the same shape. {@code main} writes it as a 16-bit PNG for the
 * whole-process comparison (scripts/bench/mesh_peer.py): {@code SmoothBumps OUT.png [SIZE, default 4096]}.
 */
public final class SmoothBumps {
    private SmoothBumps() {}

    public static HeightMap of(int w, int h, long seed) {
        Random rnd = new Random(seed);
        int waves = 3, size = Math.min(w, h);
        // sin(fx x + fy y + phase) = sin(fx x) cos(fy y + phase) + cos(fx x) sin(fy y + phase): per-axis tables keep 4096² quick
        double[][] cx = new double[waves][w], sx = new double[waves][w], cy = new double[waves][h], sy = new double[waves][h];
        for (int k = 0; k < waves; k++) {
            double wavelength = size * (0.25 + 0.25 * rnd.nextDouble()), angle = rnd.nextDouble() * Math.PI, phase = rnd.nextDouble() * 2 * Math.PI;
            double fx = 2 * Math.PI / wavelength * Math.cos(angle), fy = 2 * Math.PI / wavelength * Math.sin(angle);
            for (int x = 0; x < w; x++) {
                cx[k][x] = Math.cos(fx * (x + 0.5));
                sx[k][x] = Math.sin(fx * (x + 0.5));
            }
            for (int y = 0; y < h; y++) {
                cy[k][y] = Math.cos(fy * (y + 0.5) + phase);
                sy[k][y] = Math.sin(fy * (y + 0.5) + phase);
            }
        }
        float[] d = new float[w * h];
        float lo = Float.MAX_VALUE, hi = -Float.MAX_VALUE;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double v = 0;
                for (int k = 0; k < waves; k++) v += sx[k][x] * cy[k][y] + cx[k][x] * sy[k][y];
                int i = y * w + x;
                d[i] = (float) v;
                lo = Math.min(lo, d[i]);
                hi = Math.max(hi, d[i]);
            }
        for (int i = 0; i < d.length; i++) d[i] = (d[i] - lo) / (hi - lo);
        return new HeightMap(w, h, d);
    }

    public static void main(String[] args) {
        if (args.length < 1) throw new IllegalArgumentException("usage: SmoothBumps OUT.png [SIZE, default 4096]");
        int size = args.length > 1 ? Integer.parseInt(args[1]) : 4096;
        HeightMapFiles.write(of(size, size, 7), Path.of(args[0]), 16);
    }
}
