package org.treps.rti;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import javax.imageio.ImageIO;
import org.treps.model.RgbaImage;

/**
 * A Relight-folder reader written from OpenLIME's side (issue 13's description and ShaderRTI.js's
 * arithmetic), not from {@link RelightFolder}: info.json gives type, colorspace, nplanes and per-plane
 * scale/bias; plane_j.jpg holds planes 3j..3j+2 in R,G,B, top row first; a plane value is
 * (byte/255 − bias)·scale. ptm/lrgb: plane 0..2 the colour, then 1, x, y, x², xy, y² of the luminance;
 * hsh/rgb: plane 3k+c is hemispherical-harmonic coefficient k of channel c.
 */
final class RelightReader {
    final Map<String, Object> info;
    final int width, height, nplanes;
    final String type, colorspace;
    final double[] lights, scale, bias;
    final float[][] planes;

    RelightReader(Path dir) throws IOException {
        info = JsonTrees.object(JsonTrees.parse(Files.readString(dir.resolve("info.json"), StandardCharsets.UTF_8)));
        width = (int) number("width");
        height = (int) number("height");
        nplanes = (int) number("nplanes");
        type = (String) info.get("type");
        colorspace = (String) info.get("colorspace");
        if (!"jpg".equals(info.get("format"))) throw new IOException("format " + info.get("format"));
        lights = JsonTrees.numbers(info.get("lights"));
        Map<String, Object> material = JsonTrees.object(((java.util.List<?>) info.get("materials")).get(0));
        scale = JsonTrees.numbers(material.get("scale"));
        bias = JsonTrees.numbers(material.get("bias"));
        if (scale.length != nplanes || bias.length != nplanes) throw new IOException("materials need " + nplanes + " scales and biases");
        planes = new float[nplanes][width * height];
        for (int j = 0; 3 * j < nplanes; j++) {
            BufferedImage image = ImageIO.read(dir.resolve("plane_" + j + ".jpg").toFile());
            if (image.getWidth() != width || image.getHeight() != height) throw new IOException("plane_" + j + " has the wrong size");
            int[] argb = image.getRGB(0, 0, width, height, null, 0, width);   // top row first
            for (int c = 0; c < 3 && 3 * j + c < nplanes; c++) {
                int p = 3 * j + c;
                for (int i = 0; i < argb.length; i++) planes[p][i] = (float) (((argb[i] >> (16 - 8 * c) & 0xff) / 255.0 - bias[p]) * scale[p]);
            }
        }
    }

    double number(String key) { return ((Number) info.get(key)).doubleValue(); }

    /** The image under the light (x, y) (z = sqrt(1 − x² − y²)), as OpenLIME's shader computes it. */
    RgbaImage relight(double x, double y) {
        double z = Math.sqrt(Math.max(0, 1 - x * x - y * y));
        double[] b = type.equals("ptm") ? new double[] {1, x, y, x * x, x * y, y * y} : hsh(x, y, z);
        int[] out = new int[width * height];
        for (int i = 0; i < out.length; i++) {
            double r, g, bl;
            if (colorspace.equals("lrgb")) {
                double l = 0;
                for (int k = 0; k < b.length; k++) l += b[k] * planes[3 + k][i];
                r = l * planes[0][i];
                g = l * planes[1][i];
                bl = l * planes[2][i];
            } else {
                r = 0; g = 0; bl = 0;
                for (int k = 0; k < b.length; k++) {
                    r += b[k] * planes[3 * k][i];
                    g += b[k] * planes[3 * k + 1][i];
                    bl += b[k] * planes[3 * k + 2][i];
                }
            }
            out[i] = 0xff000000 | unit(r) << 16 | unit(g) << 8 | unit(bl);
        }
        return new RgbaImage(width, height, out);
    }

    /** OpenLIME's HSH.lightWeights, transcribed from ShaderRTI.js (its PI = 3.1415 and minimum elevation 0.15). */
    static double[] hsh(double x, double y, double z) {
        double pi = 3.1415;
        double phi = Math.atan2(y, x);
        if (phi < 0) phi = 2 * pi + phi;
        double theta = Math.min(Math.acos(z), pi / 2 - 0.15);
        double cosP = Math.cos(phi), cosT = Math.cos(theta), cosT2 = cosT * cosT;
        return new double[] {
                1.0 / Math.sqrt(2 * pi),
                Math.sqrt(6 / pi) * (cosP * Math.sqrt(cosT - cosT2)),
                Math.sqrt(3 / (2 * pi)) * (-1 + 2 * cosT),
                Math.sqrt(6 / pi) * (Math.sqrt(cosT - cosT2) * Math.sin(phi)),
                Math.sqrt(30 / pi) * (Math.cos(2 * phi) * (-cosT + cosT2)),
                Math.sqrt(30 / pi) * (cosP * (-1 + 2 * cosT) * Math.sqrt(cosT - cosT2)),
                Math.sqrt(5 / (2 * pi)) * (1 - 6 * cosT + 6 * cosT2),
                Math.sqrt(30 / pi) * ((-1 + 2 * cosT) * Math.sqrt(cosT - cosT2) * Math.sin(phi)),
                Math.sqrt(30 / pi) * ((-cosT + cosT2) * Math.sin(2 * phi)),
        };
    }

    private static int unit(double v) { return (int) Math.round(Math.max(0, Math.min(1, v)) * 255); }
}
