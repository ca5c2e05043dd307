package org.treps.io.maps;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.DataBufferInt;
import java.awt.image.DataBufferUShort;
import java.awt.image.WritableRaster;
import org.treps.io.PngEncoder;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/**
 * Unit normals to channel values and back: c = round((n + 1) / 2 * 255) at 8 bits, round((n + 1) / 2 * 65535)
 * at 16, green negated in convention {@link YAxis#DOWN}. The one place {@link NormalMapFiles} and
 * {@link NormalMapRows} agree on the numbers.
 */
final class NormalMapPixels {
    private NormalMapPixels() {}

    /** The RGB samples {@link #toImage} holds, for the PNG encoder. */
    static PngEncoder.Pixels pngPixels(NormalMap map, YAxis y) {
        float[] n = map.data();
        byte[] rgb = new byte[n.length];
        float sy = y == YAxis.UP ? 1f : -1f;
        for (int i = 0; i < n.length; i += 3) {
            rgb[i] = (byte) encode(n[i]);
            rgb[i + 1] = (byte) encode(sy * n[i + 1]);
            rgb[i + 2] = (byte) encode(n[i + 2]);
        }
        return new PngEncoder.Pixels(map.width(), map.height(), 3, 1, rgb);
    }

    /** The map as 16-bit RGB samples (big-endian, c = round((n + 1) / 2 * 65535)), for the PNG encoder. */
    static PngEncoder.Pixels pngPixels16(NormalMap map, YAxis y) {
        float[] n = map.data();
        byte[] rgb = new byte[2 * n.length];
        float sy = y == YAxis.UP ? 1f : -1f;
        for (int i = 0; i < n.length; i++) {
            int c = encode16(i % 3 == 1 ? sy * n[i] : n[i]);
            rgb[2 * i] = (byte) (c >>> 8);
            rgb[2 * i + 1] = (byte) c;
        }
        return new PngEncoder.Pixels(map.width(), map.height(), 3, 2, rgb);
    }

    static BufferedImage toImage(NormalMap map, YAxis y) {
        int w = map.width(), h = map.height();
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        float[] n = map.data();
        // straight into the raster: setRGB would go through the colour model pixel by pixel
        int[] rgb = ((DataBufferInt) img.getRaster().getDataBuffer()).getData();
        float sy = y == YAxis.UP ? 1f : -1f;
        for (int i = 0; i < rgb.length; i++)
            rgb[i] = encode(n[3 * i]) << 16 | encode(sy * n[3 * i + 1]) << 8 | encode(n[3 * i + 2]);
        return img;
    }

    /** A 16-bit-a-channel RGB image (what the PNG writer stores as bit depth 16, colour type 2). */
    static BufferedImage toImage16(NormalMap map, YAxis y) {
        int w = map.width(), h = map.height();
        ComponentColorModel cm = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_sRGB), new int[] {16, 16, 16},
                false, false, Transparency.OPAQUE, DataBuffer.TYPE_USHORT);
        WritableRaster raster = cm.createCompatibleWritableRaster(w, h);
        short[] out = ((DataBufferUShort) raster.getDataBuffer()).getData();
        float[] n = map.data();
        float sy = y == YAxis.UP ? 1f : -1f;
        for (int i = 0; i < w * h; i++) {
            out[3 * i] = (short) encode16(n[3 * i]);
            out[3 * i + 1] = (short) encode16(sy * n[3 * i + 1]);
            out[3 * i + 2] = (short) encode16(n[3 * i + 2]);
        }
        return new BufferedImage(cm, raster, false, null);
    }

    static int encode(float v) {
        int c = Math.round((v + 1) * 127.5f);
        return c < 0 ? 0 : Math.min(c, 255);
    }

    static int encode16(float v) {
        int c = (int) Math.round((v + 1) * 32767.5);
        return c < 0 ? 0 : Math.min(c, 65535);
    }

    static float decode(int c) {
        return c / 127.5f - 1f;
    }

    /** A channel value of {@code max} (255 for 8 bits, 65535 for 16) to -1..1. */
    static float decode(int c, int max) {
        return max == 255 ? decode(c) : c / (max / 2f) - 1f;
    }
}
