package org.treps.bench.render;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.io.ImageFiles;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;
import org.jogamp.java3d.Transform3D;

/**
 * Writes the screenshots of docs/rendering.md through OSMesa: a seeded canvas of dabbed strokes, each shading model.
 * Run: java -cp target/classes:target/test-classes:$(deps) org.treps.bench.render.DocImages docs/images
 */
public final class DocImages {
    static final int W = 480, H = 320;

    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "docs/images");
        Files.createDirectories(dir);
        float[] height = new float[W * H];
        RgbaImage colour = strokes(height, 7);
        NormalMap normals = normalsOf(height, 6.0);
        ImageFiles.writePng(colour, dir.resolve("sample-colour.png"));
        byte[] rgb = org.treps.render.NormalTexture.encode(normals, 1);
        int[] encoded = new int[W * H];
        for (int i = 0; i < encoded.length; i++)
            encoded[i] = 0xff000000 | (rgb[3 * i] & 0xff) << 16 | (rgb[3 * i + 1] & 0xff) << 8 | rgb[3 * i + 2] & 0xff;
        ImageFiles.writePng(new RgbaImage(W, H, encoded), dir.resolve("sample-normal.png"));
        Lighting lighting = Lighting.defaults().withLights(List.of(Light.white(0.2, 0.2, 0.35), Light.warm(0.9, 0.8, 0.5)))
                .withMaterial(0.15, 0.8, 0.45, 40);
        try (OffscreenRenderer r = OffscreenRenderer.open(); CanvasTextures t = r.upload(colour, normals, n -> {})) {
            for (Shading s : Shading.values())
                ImageFiles.writePng(r.render(t, s, forModel(s, lighting), W, H), dir.resolve("render-" + s.cliName() + ".png"));
        }
        if (Canvases.displayAvailable()) {
            try (CanvasViewer v = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, lighting)) {
                Transform3D view = v.homeTransform(), turn = new Transform3D(), tilt = new Transform3D();
                turn.rotY(0.35);
                tilt.rotX(-0.25);
                turn.mul(tilt);
                turn.mul(view);
                v.setViewTransform(turn);
                java.awt.image.BufferedImage shot = v.renderOffScreen();
                int[] px = shot.getRGB(0, 0, W, H, null, 0, W);
                for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
                ImageFiles.writePng(new RgbaImage(W, H, px), dir.resolve("java3d-phong-orbited.png"));
            }
        }
        System.exit(0);   // Java 3D's renderer threads do not stop by themselves
    }

    /** Gouraud has one light and no highlight; Cook-Torrance's unnormalised Beckmann term wants a smaller k_s. */
    static Lighting forModel(Shading s, Lighting l) {
        return switch (s) {
            case GOURAUD -> l.withLight(Light.white(0.2, 0.2, 0.35));
            case COOK_TORRANCE -> l.withSpecular(0.12).withMicrofacets(0.35, 0.2);
            default -> l;
        };
    }

    /** Dabs of paint along random short strokes; heights add up where strokes overlap, like impasto. */
    static RgbaImage strokes(float[] height, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        int[] px = new int[W * H];
        java.util.Arrays.fill(px, 0xffe8e0d0);
        int[][] palette = {{200, 60, 40}, {230, 180, 60}, {40, 90, 160}, {60, 140, 80}, {240, 240, 230}, {120, 50, 110}};
        for (int s = 0; s < 260; s++) {
            int[] c = palette[random.nextInt(palette.length)];
            double x = random.nextDouble(W), y = random.nextDouble(H), angle = random.nextDouble(Math.PI);
            double length = random.nextDouble(20, 70), radius = random.nextDouble(4, 10);
            for (double d = 0; d < length; d += 1.5) {
                double cx = x + d * Math.cos(angle), cy = y + d * Math.sin(angle);
                for (int yy = (int) (cy - radius); yy <= cy + radius; yy++)
                    for (int xx = (int) (cx - radius); xx <= cx + radius; xx++) {
                        if (xx < 0 || yy < 0 || xx >= W || yy >= H) continue;
                        double r2 = ((xx - cx) * (xx - cx) + (yy - cy) * (yy - cy)) / (radius * radius);
                        if (r2 > 1) continue;
                        int i = yy * W + xx;
                        height[i] = Math.max(height[i], (float) (0.3 * (1 - r2) + 0.02 * s / 26.0));
                        px[i] = 0xff000000 | c[0] << 16 | c[1] << 8 | c[2];
                    }
            }
        }
        return new RgbaImage(W, H, px);
    }

    /** Central differences; {@code relief} turns height 0..1 into pixels of relief. */
    static NormalMap normalsOf(float[] height, double relief) {
        float[] xyz = new float[3 * W * H];
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double dx = (height[y * W + Math.min(W - 1, x + 1)] - height[y * W + Math.max(0, x - 1)]) * relief / 2;
                double dyDown = (height[Math.min(H - 1, y + 1) * W + x] - height[Math.max(0, y - 1) * W + x]) * relief / 2;
                double nx = -dx, ny = dyDown, nz = 1, len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                int i = 3 * (y * W + x);
                xyz[i] = (float) (nx / len);
                xyz[i + 1] = (float) (ny / len);
                xyz[i + 2] = (float) (nz / len);
            }
        return new NormalMap(W, H, xyz);
    }
}
