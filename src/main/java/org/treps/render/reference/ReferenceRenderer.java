package org.treps.render.reference;

import java.util.stream.IntStream;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.CanvasSpace;
import org.treps.render.GouraudLightMap;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.NormalTexture;
import org.treps.render.Relief;
import org.treps.render.Shading;

/**
 * The shading equations in plain Java, one output pixel per texel, evaluated in double precision on the
 * 8-bit normal texture the GPU hosts sample. Tests hold the GLSL shaders and the Java 3D scene to it.
 * Equations: docs/rendering.md.
 */
public final class ReferenceRenderer {
    private ReferenceRenderer() {}

    /**
     * Shades {@code colour} (not modified) with {@code normals} (not modified, same size) under {@code lighting}.
     * @return an opaque image the size of the inputs
     */
    public static RgbaImage render(RgbaImage colour, NormalMap normals, Shading shading, Lighting lighting) {
        int w = colour.width(), h = colour.height();
        if (!normals.sameSize(w, h))
            throw new IllegalArgumentException("colour is " + w + "x" + h + " but normals are " + normals.width() + "x" + normals.height());
        CanvasSpace space = CanvasSpace.of(w, h);
        int[] out = new int[w * h];
        if (shading == Shading.GOURAUD) {
            byte[] texture = NormalTexture.encode(normals, lighting.bumpStrength());
            Dot3 dot3 = new Dot3(GouraudLightMap.colour(lighting, space), lighting.light().rgb());
            IntStream.range(0, h).parallel().forEach(y -> {
                for (int x = 0, i = y * w; x < w; x++, i++) out[i] = dot3.shade(colour.pixels()[i], texture, 3 * i);
            });
        } else {
            byte[] texture = NormalTexture.encode(normals, 1.0);
            PixelShader shader = new PixelShader(shading, lighting, space);
            IntStream.range(0, h).parallel().forEach(y -> {
                for (int x = 0, i = y * w; x < w; x++, i++)
                    out[i] = shader.shade(colour.pixels()[i], texture, 3 * i, (x + 0.5) / w, (y + 0.5) / h);
            });
        }
        return new RgbaImage(w, h, out);
    }

    /**
     * As above with the height field {@code heights} (not modified, same size; a height of 1 stands {@code depthPx}
     * pixels): cast shadows, ambient occlusion and parallax as {@code relief} asks, found by marching rays through the
     * heights ({@link ReliefTracer}), independently of the horizon map the GPU hosts sample. Gouraud and flat ignore
     * the relief, as on the GPU.
     */
    public static RgbaImage render(RgbaImage colour, NormalMap normals, HeightMap heights, double depthPx, Relief relief,
                                   Shading shading, Lighting lighting) {
        if (!relief.usesHeight() || !shading.usesShader() || shading == Shading.FLAT) return render(colour, normals, shading, lighting);
        int w = colour.width(), h = colour.height();
        if (!normals.sameSize(w, h) || !heights.sameSize(w, h))
            throw new IllegalArgumentException("colour, normals and heights differ in size: " + w + "x" + h + ", " + normals + ", " + heights);
        CanvasSpace space = CanvasSpace.of(w, h);
        byte[] texture = NormalTexture.encode(normals, 1.0);
        Lighting lit = relief.eye() == null ? lighting : lighting.withViewer(relief.eye().x(), relief.eye().y(), relief.eye().z());
        PixelShader shader = new PixelShader(shading, lit, space);
        ReliefTracer tracer = new ReliefTracer(heights, depthPx);
        double[][] lights = lighting.shadedLights().stream().map(l -> new double[] {l.x() * w, l.y() * h, l.z() * w}).toArray(double[][]::new);
        double radius = relief.lightSize() * w / 2;
        double[] eye = relief.eye() == null ? null : new double[] {relief.eye().x() * w, relief.eye().y() * h, relief.eye().z() * w};
        int[] out = new int[w * h];
        IntStream.range(0, h).parallel().forEach(y -> {
            double[] visible = new double[lights.length];
            for (int x = 0; x < w; x++) {
                double sx = x + 0.5, sy = y + 0.5;
                if (eye != null) {
                    double[] hit = tracer.parallaxHit(sx, sy, eye[0], eye[1], eye[2]);
                    sx = hit[0];
                    sy = hit[1];
                }
                // colour and normal from the texel the surface point lies in, as a GL_NEAREST lookup would
                int tx = Math.max(0, Math.min(w - 1, (int) Math.floor(sx))), ty = Math.max(0, Math.min(h - 1, (int) Math.floor(sy)));
                int i = ty * w + tx;
                for (int k = 0; k < lights.length; k++) {
                    if (!relief.shadows()) { visible[k] = 1; continue; }
                    Light l = lighting.shadedLights().get(k);
                    if (l.directional()) {
                        // a light at infinity: a point far along its direction (y flips to the pixels' down), whose
                        // disc subtends what a light of this size does one canvas width away, as the shaders take it
                        double far = FAR_WIDTHS * w;
                        visible[k] = tracer.visibility(sx, sy, sx + far * l.x(), sy - far * l.y(), far * l.z(), radius * FAR_WIDTHS);
                    } else {
                        visible[k] = tracer.visibility(sx, sy, lights[k][0], lights[k][1], lights[k][2], radius);
                    }
                }
                double open = relief.occlusion() ? tracer.openness(sx, sy) : 1;
                double z = heights.data()[i] * depthPx / w;
                out[y * w + x] = shader.shade(colour.pixels()[i], texture, 3 * i, sx / w, sy / h, z, open, visible);
            }
        });
        return new RgbaImage(w, h, out);
    }

    /** How far (canvas widths) the reference puts a directional light when it traces its shadow. */
    private static final double FAR_WIDTHS = 1000;

    static int pack(double r, double g, double b) {
        return 0xff000000 | toByte(r) << 16 | toByte(g) << 8 | toByte(b);
    }

    static int toByte(double c) { return (int) Math.round(Math.max(0, Math.min(1, c)) * 255); }

    /**
     * GL_COMBINE DOT3_RGB in unit 0 (normal texture . constant light-map colour), then MODULATE by the colour
     * texture in unit 1 and by the light colour (constant) in unit 2, as the fixed-function pipeline computes it.
     */
    record Dot3(int lightMap, int lightColour) {
        int shade(int argb, byte[] normals, int at) {
            double dot = 4 * ((byteOf(normals[at]) - 0.5) * (channel(lightMap, 16) - 0.5)
                    + (byteOf(normals[at + 1]) - 0.5) * (channel(lightMap, 8) - 0.5)
                    + (byteOf(normals[at + 2]) - 0.5) * (channel(lightMap, 0) - 0.5));
            dot = Math.max(0, Math.min(1, dot));
            return pack(channel(argb, 16) * dot * channel(lightColour, 16),
                    channel(argb, 8) * dot * channel(lightColour, 8),
                    channel(argb, 0) * dot * channel(lightColour, 0));
        }

        private static double byteOf(byte b) { return (b & 0xff) / 255.0; }
    }

    static double channel(int rgb, int shift) { return (rgb >> shift & 0xff) / 255.0; }
}
