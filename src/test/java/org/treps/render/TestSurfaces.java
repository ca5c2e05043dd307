package org.treps.render;

import java.util.SplittableRandom;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/** Seeded test canvases: colour images and normal maps of analytic height fields. */
final class TestSurfaces {
    private TestSurfaces() {}

    static RgbaImage uniform(int w, int h, int rgb) {
        int[] px = new int[w * h];
        java.util.Arrays.fill(px, 0xff000000 | rgb);
        return new RgbaImage(w, h, px);
    }

    /** A smooth colour gradient with seeded speckle, so every channel and position differs. */
    static RgbaImage painting(int w, int h, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int r = clamp(60 + 160 * x / w + random.nextInt(-20, 21));
                int g = clamp(200 - 120 * y / h + random.nextInt(-20, 21));
                int b = clamp(90 + 80 * (x + y) / (w + h) + random.nextInt(-20, 21));
                px[y * w + x] = 0xff000000 | r << 16 | g << 8 | b;
            }
        return new RgbaImage(w, h, px);
    }

    /** Normals of a height field made of seeded Gaussian bumps and dents (height in canvas widths). */
    static NormalMap bumpy(int w, int h, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        int bumps = 12;
        double[][] b = new double[bumps][];
        for (int i = 0; i < bumps; i++)
            b[i] = new double[] {random.nextDouble(w), random.nextDouble(h), random.nextDouble(2, 8), random.nextDouble(-4, 4)};
        return fromHeight(w, h, (x, y) -> {
            double z = 0;
            for (double[] k : b) z += k[3] * Math.exp(-((x - k[0]) * (x - k[0]) + (y - k[1]) * (y - k[1])) / (2 * k[2] * k[2]));
            return z;
        });
    }

    /** One round bump of {@code radius} pixels centred on the canvas, {@code peak} pixels tall. */
    static NormalMap bump(int w, int h, double radius, double peak) {
        return fromHeight(w, h, (x, y) -> {
            double dx = x - w / 2.0, dy = y - h / 2.0;
            return peak * Math.exp(-(dx * dx + dy * dy) / (2 * radius * radius));
        });
    }

    interface Height { double at(double x, double y); }

    /** Normals of {@code height} (pixels, image coordinates y down) in the model's +y-up convention. */
    static NormalMap fromHeight(int w, int h, Height height) {
        float[] xyz = new float[3 * w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double px = x + 0.5, py = y + 0.5;
                double dzdx = (height.at(px + 0.5, py) - height.at(px - 0.5, py));
                double dzdyDown = (height.at(px, py + 0.5) - height.at(px, py - 0.5));
                // surface z(x, y_up): d/dy_up = -d/dy_down
                double nx = -dzdx, ny = dzdyDown, nz = 1;
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                int i = 3 * (y * w + x);
                xyz[i] = (float) (nx / len);
                xyz[i + 1] = (float) (ny / len);
                xyz[i + 2] = (float) (nz / len);
            }
        return new NormalMap(w, h, xyz);
    }

    /** Writes {@code colour} to DIR/colour.png and {@code normals} (8-bit RGB encoding) to DIR/normal.png. */
    static java.nio.file.Path[] writePngs(java.nio.file.Path dir, RgbaImage colour, NormalMap normals) throws java.io.IOException {
        java.nio.file.Path c = dir.resolve("colour.png"), n = dir.resolve("normal.png");
        javax.imageio.ImageIO.write(ImageComparison.toBuffered(colour), "png", c.toFile());
        byte[] enc = NormalTexture.encode(normals, 1);
        int w = normals.width();
        java.awt.image.BufferedImage b = new java.awt.image.BufferedImage(w, normals.height(), java.awt.image.BufferedImage.TYPE_INT_RGB);
        for (int i = 0; i < w * normals.height(); i++)
            b.setRGB(i % w, i / w, (enc[3 * i] & 0xff) << 16 | (enc[3 * i + 1] & 0xff) << 8 | enc[3 * i + 2] & 0xff);
        javax.imageio.ImageIO.write(b, "png", n.toFile());
        return new java.nio.file.Path[] {c, n};
    }

    private static int clamp(int c) { return Math.max(0, Math.min(255, c)); }
}
