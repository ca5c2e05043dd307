package org.treps.render.reference;

import java.util.stream.IntStream;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.CanvasSpace;
import org.treps.render.GouraudLightMap;
import org.treps.render.Lighting;
import org.treps.render.NormalTexture;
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
