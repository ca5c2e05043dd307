package org.treps.ui;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/** Turns the model's float maps into pictures for the image pane (display only; exports live in io). */
final class PreviewImages {
    private PreviewImages() {}

    static BufferedImage colour(RgbaImage image) {
        BufferedImage out = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        System.arraycopy(image.pixels(), 0, pixels(out), 0, image.pixels().length);
        return out;
    }

    /** Height 0 black, 1 white. */
    static BufferedImage height(HeightMap map) {
        BufferedImage out = new BufferedImage(map.width(), map.height(), BufferedImage.TYPE_INT_RGB);
        int[] dst = pixels(out);
        float[] h = map.data();
        for (int i = 0; i < dst.length; i++) {
            int g = byteOf(h[i]);
            dst[i] = g << 16 | g << 8 | g;
        }
        return out;
    }

    /** The usual tangent-space colouring: x,y,z in -1..1 to R,G,B 0..255 (flat is 128,128,255). */
    static BufferedImage normal(NormalMap map) {
        BufferedImage out = new BufferedImage(map.width(), map.height(), BufferedImage.TYPE_INT_RGB);
        int[] dst = pixels(out);
        float[] n = map.data();
        for (int i = 0, j = 0; i < dst.length; i++, j += 3) {
            dst[i] = byteOf(n[j] * 0.5f + 0.5f) << 16 | byteOf(n[j + 1] * 0.5f + 0.5f) << 8 | byteOf(n[j + 2] * 0.5f + 0.5f);
        }
        return out;
    }

    /** Whether a height map has any relief at all (the GUI warns when a build came out flat). */
    static boolean isFlat(HeightMap map) {
        float[] h = map.data();
        float min = Float.MAX_VALUE, max = -Float.MAX_VALUE;
        for (float v : h) {
            if (v < min) min = v;
            if (v > max) max = v;
        }
        return max - min < 1e-6f;
    }

    private static int byteOf(float v) {
        if (!(v > 0)) return 0;
        if (v >= 1) return 255;
        return Math.round(v * 255f);
    }

    private static int[] pixels(BufferedImage img) {
        return ((DataBufferInt) img.getRaster().getDataBuffer()).getData();
    }
}
