package org.treps.io.capture;

import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.treps.capture.LightSet;
import org.treps.capture.SphereLights;
import org.treps.io.ImageFiles;

/**
 * The ground truth that scripts/capture/render_truth.py rendered with Blender Cycles into src/test/resources/capture:
 * the photos and their LP files, the relief's analytic normals and height, its depth and the sphere's outline.
 */
final class CycleTruth {
    static final Path ROOT = Path.of("src/test/resources/capture");

    final int width, height;
    final float[] normals;      // unit, +y up
    final float[] height01;
    final double depthPixels;
    final SphereLights.Circle sphere;

    private CycleTruth() throws IOException {
        BufferedImage n = ImageFiles.readBuffered(ROOT.resolve("truth_normal.png"));
        width = n.getWidth();
        height = n.getHeight();
        normals = new float[3 * width * height];
        Raster r = n.getRaster();
        int[] px = new int[3];
        for (int y = 0; y < height; y++) for (int x = 0; x < width; x++) {
            r.getPixel(x, y, px);
            double a = px[0] / 32767.5 - 1, b = px[1] / 32767.5 - 1, c = px[2] / 32767.5 - 1, len = Math.sqrt(a * a + b * b + c * c);
            int i = 3 * (y * width + x);
            normals[i] = (float) (a / len); normals[i + 1] = (float) (b / len); normals[i + 2] = (float) (c / len);
        }
        Raster h = ImageFiles.readBuffered(ROOT.resolve("truth_height.png")).getRaster();
        height01 = new float[width * height];
        for (int y = 0; y < height; y++) for (int x = 0; x < width; x++) height01[y * width + x] = h.getSample(x, y, 0) / 65535f;
        double depth = 0, pixel = 0, cx = 0, cy = 0, rad = 0;
        for (String line : Files.readAllLines(ROOT.resolve("truth.txt"))) {
            String[] f = line.split(" ");
            switch (f[0]) {
                case "depth" -> depth = Double.parseDouble(f[1]);
                case "pixel" -> pixel = Double.parseDouble(f[1]);
                case "sphere" -> { cx = Double.parseDouble(f[1]); cy = Double.parseDouble(f[2]); rad = Double.parseDouble(f[3]); }
                default -> { }
            }
        }
        depthPixels = depth / pixel;
        sphere = new SphereLights.Circle(cx, cy, rad);
    }

    private static CycleTruth instance;

    static synchronized CycleTruth get() throws IOException {
        if (instance == null) instance = new CycleTruth();
        return instance;
    }

    /** The sphere and a margin round it, left out of the fit and of every statistic. */
    boolean[] sphereMask() { return sphere.mask(width, height, 1.1); }

    static Path lp(String set) { return ROOT.resolve(set).resolve("lights.lp"); }

    static List<LpFile.Entry> entries(String set) { return LpFile.read(lp(set)); }

    static LightSet lights(List<LpFile.Entry> e, double sx, double sy) {
        return LightSet.of(e.stream().map(x -> new double[] {sx * x.x(), sy * x.y(), x.z()}).toList());
    }

    static LinearPhotos photos(String set) {
        return new LinearPhotos(entries(set).stream().map(LpFile.Entry::photo).toList(), LinearPhotos.Encoding.SRGB, Long.MAX_VALUE);
    }
}
