package org.treps.rti;

import java.nio.file.Path;
import java.util.Random;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

/** Surfaces for the RTI tests: the main sample, built once per JVM, and analytic ones. */
final class RtiSurfaces {
    record Surface(RgbaImage colour, NormalMap normals) {}

    private static Surface sample;

    private RtiSurfaces() {}

    /** samples/astronaut-strokes (1024x768) built with the standard chain, as {@code treps rti} builds it. */
    static synchronized Surface sample() {
        if (sample == null) {
            Painting p = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
            NormalMap n = SurfaceBuilder.build(p, ChainPresets.presetOrFile("standard"), BuildOptions.defaults()).normalMap();
            sample = new Surface(p.colour(), n);
        }
        return sample;
    }

    /** A spherical cap (dome) of radius {@code r} pixels in the middle of a flat {@code w}x{@code h} canvas, light grey. */
    static Surface dome(int w, int h, double r) {
        float[] xyz = new float[3 * w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double dx = (x + 0.5 - w / 2.0) / r, dyUp = -(y + 0.5 - h / 2.0) / r;   // normal maps have +y up
                double d2 = dx * dx + dyUp * dyUp;
                int i = 3 * (y * w + x);
                if (d2 < 0.81) {   // the cap's rim at 0.9 r keeps its slopes below 65 degrees
                    xyz[i] = (float) dx;
                    xyz[i + 1] = (float) dyUp;
                    xyz[i + 2] = (float) Math.sqrt(1 - d2);
                } else xyz[i + 2] = 1;
            }
        return new Surface(uniform(w, h, 0xc8c8c8), new NormalMap(w, h, xyz));
    }

    static RgbaImage uniform(int w, int h, int rgb) {
        int[] p = new int[w * h];
        java.util.Arrays.fill(p, 0xff000000 | rgb);
        return new RgbaImage(w, h, p);
    }

    /** Seeded random colours and gently random normals. */
    static Surface random(int w, int h, long seed) {
        Random rnd = new Random(seed);
        int[] p = new int[w * h];
        float[] xyz = new float[3 * w * h];
        for (int i = 0; i < p.length; i++) {
            p[i] = 0xff000000 | rnd.nextInt(1 << 24);
            double nx = rnd.nextGaussian() * 0.4, ny = rnd.nextGaussian() * 0.4, len = Math.sqrt(nx * nx + ny * ny + 1);
            xyz[3 * i] = (float) (nx / len);
            xyz[3 * i + 1] = (float) (ny / len);
            xyz[3 * i + 2] = (float) (1 / len);
        }
        return new Surface(new RgbaImage(w, h, p), new NormalMap(w, h, xyz));
    }
}
