package org.treps.io.maps;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.Raster;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/**
 * Red, green and blue of an image at their own depth: a 16-bit RGB PNG keeps its 16 bits (ImageFiles.read
 * would cut them to 8); palette and grey images go through ARGB at 8 bits.
 */
final class ImageChannels {
    /** The largest channel value: 255 for 8 bits, 65535 for 16. */
    final int max;
    private final Raster raster;
    /** 8-bit red, green, blue a pixel, rows {@link #stride} bytes apart from {@link #offset} (a quarter less to hold than ARGB). */
    private final byte[] rgb;
    private final int stride, offset;
    private final int[] pixel;

    private ImageChannels(int max, Raster raster, RgbaImage argb) {
        this.max = max;
        this.raster = raster;
        this.stride = argb == null ? 0 : 3 * argb.width();
        this.offset = 0;
        this.rgb = argb == null ? null : packed(argb.pixels());
        this.pixel = raster == null ? null : new int[raster.getNumBands()];
    }

    /** 8-bit samples as rows of {@code stride} bytes, the first pixel's red at {@code offset}. */
    ImageChannels(byte[] rgb, int stride, int offset) {
        this.max = 255;
        this.raster = null;
        this.rgb = rgb;
        this.stride = stride;
        this.offset = offset;
        this.pixel = null;
    }

    private static byte[] packed(int[] argb) {
        byte[] out = new byte[3 * argb.length];
        for (int i = 0, o = 0; i < argb.length; i++, o += 3) {
            out[o] = (byte) (argb[i] >> 16);
            out[o + 1] = (byte) (argb[i] >> 8);
            out[o + 2] = (byte) argb[i];
        }
        return out;
    }

    static ImageChannels of(BufferedImage image) {
        ColorModel cm = image.getColorModel();
        if (cm instanceof ComponentColorModel && cm.getNumColorComponents() == 3
                && cm.getColorSpace().getType() == ColorSpace.TYPE_RGB && cm.getComponentSize(0) > 8)
            return new ImageChannels((1 << cm.getComponentSize(0)) - 1, image.getRaster(), null);
        return new ImageChannels(255, null, ImageFiles.toRgba(image));
    }

    /** Pixel (x, y)'s red, green and blue into {@code rgb[0..2]}. */
    void get(int x, int y, int[] rgb) {
        if (raster == null) {
            int i = y * stride + offset + 3 * x;
            rgb[0] = this.rgb[i] & 0xFF;
            rgb[1] = this.rgb[i + 1] & 0xFF;
            rgb[2] = this.rgb[i + 2] & 0xFF;
            return;
        }
        raster.getPixel(x, y, pixel);
        rgb[0] = pixel[0];
        rgb[1] = pixel[1];
        rgb[2] = pixel[2];
    }
}
