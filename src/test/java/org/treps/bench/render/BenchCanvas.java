package org.treps.bench.render;

import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/** A cheap procedural 4096x4096 canvas for the frame-rate benchmarks: ridged paint, every normal distinct. */
final class BenchCanvas {
    static final int SIDE = 4096, FRAME_W = 1920, FRAME_H = 1080;

    private BenchCanvas() {}

    static RgbaImage colour() {
        int[] px = new int[SIDE * SIDE];
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++)
                px[y * SIDE + x] = 0xff000000 | (x * 255 / SIDE) << 16 | (y * 255 / SIDE) << 8 | ((x ^ y) & 0xff);
        return new RgbaImage(SIDE, SIDE, px);
    }

    static NormalMap normals() {
        float[] xyz = new float[3 * SIDE * SIDE];
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++) {
                double nx = 0.4 * Math.sin(x * 0.05 + Math.sin(y * 0.013)), ny = 0.4 * Math.cos(y * 0.07), nz = 1;
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                int i = 3 * (y * SIDE + x);
                xyz[i] = (float) (nx / len);
                xyz[i + 1] = (float) (ny / len);
                xyz[i + 2] = (float) (nz / len);
            }
        return new NormalMap(SIDE, SIDE, xyz);
    }

    /** Ridged paint 0..1 for the relief benchmarks: strokes of a few dozen texels, like the normals above. */
    static org.treps.model.HeightMap heights() {
        float[] h = new float[SIDE * SIDE];
        for (int y = 0; y < SIDE; y++)
            for (int x = 0; x < SIDE; x++)
                h[y * SIDE + x] = (float) (0.5 + 0.25 * Math.sin(x * 0.05 + Math.sin(y * 0.013)) + 0.25 * Math.cos(y * 0.07 + x * 0.01));
        return new org.treps.model.HeightMap(SIDE, SIDE, h);
    }
}
