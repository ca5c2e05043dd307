package org.treps.io;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.DataBufferByte;
import java.awt.image.DataBufferInt;
import java.awt.image.DirectColorModel;
import java.awt.image.PixelInterleavedSampleModel;
import java.awt.image.Raster;
import java.awt.image.SinglePixelPackedSampleModel;

/**
 * ARGB straight from a decoded image's backing array, for the layouts ImageIO's PNG and JPEG readers
 * return (8-bit interleaved RGB/RGBA/gray in sRGB, packed int RGB/ARGB). It gives exactly what
 * {@code BufferedImage.getRGB} gives for them, but {@code getRGB} goes through the colour model pixel
 * by pixel: on a cold JVM it took 1.1 s for one 2048² atlas page, longer than decoding it.
 * Anything else (16-bit, palettes, ICC profiles, premultiplied alpha) is left to the caller.
 */
final class RasterPixels {
    private RasterPixels() {}

    /** Fills {@code argb} (width x height) from {@code img}; false when its layout is not one handled here. */
    static boolean toArgb(BufferedImage img, int[] argb) {
        Raster raster = img.getRaster();
        if (raster.getParent() != null || raster.getMinX() != 0 || raster.getMinY() != 0
                || raster.getSampleModelTranslateX() != 0 || raster.getSampleModelTranslateY() != 0) return false;
        ColorModel cm = img.getColorModel();
        if (cm.isAlphaPremultiplied()) return false;
        DataBuffer buffer = raster.getDataBuffer();
        if (buffer.getNumBanks() != 1 || buffer.getOffset() != 0) return false;
        if (cm instanceof ComponentColorModel && buffer instanceof DataBufferByte bytes
                && raster.getSampleModel() instanceof PixelInterleavedSampleModel sm)
            return fromBytes(cm, sm, bytes.getData(), img.getWidth(), img.getHeight(), argb);
        if (cm instanceof DirectColorModel dcm && buffer instanceof DataBufferInt ints
                && raster.getSampleModel() instanceof SinglePixelPackedSampleModel sm)
            return fromInts(dcm, sm, ints.getData(), img.getWidth(), img.getHeight(), argb);
        return false;
    }

    private static boolean fromBytes(ColorModel cm, PixelInterleavedSampleModel sm, byte[] data, int w, int h, int[] argb) {
        for (int bits : cm.getComponentSize()) if (bits != 8) return false;
        ColorSpace cs = cm.getColorSpace();
        int bands = sm.getNumBands();
        int[] off = sm.getBandOffsets();
        int stride = sm.getPixelStride(), scan = sm.getScanlineStride();
        boolean alpha = cm.hasAlpha();
        if (cs.isCS_sRGB() && (bands == 3 && !alpha || bands == 4 && alpha)) {
            int r = off[0], g = off[1], b = off[2], a = alpha ? off[3] : -1;
            for (int y = 0; y < h; y++) {
                int i = y * scan, o = y * w;
                for (int x = 0; x < w; x++, i += stride) {
                    int av = a < 0 ? 0xFF : data[i + a] & 0xFF;
                    argb[o + x] = av << 24 | (data[i + r] & 0xFF) << 16 | (data[i + g] & 0xFF) << 8 | (data[i + b] & 0xFF);
                }
            }
            return true;
        }
        // gray is taken sample for sample (as ImageFiles' gray path does), never as linear light
        if (cs.getType() == ColorSpace.TYPE_GRAY && (bands == 1 && !alpha || bands == 2 && alpha)) {
            int g = off[0], a = alpha ? off[1] : -1;
            for (int y = 0; y < h; y++) {
                int i = y * scan, o = y * w;
                for (int x = 0; x < w; x++, i += stride) {
                    int v = data[i + g] & 0xFF;
                    int av = a < 0 ? 0xFF : data[i + a] & 0xFF;
                    argb[o + x] = av << 24 | v << 16 | v << 8 | v;
                }
            }
            return true;
        }
        return false;
    }

    private static boolean fromInts(DirectColorModel cm, SinglePixelPackedSampleModel sm, int[] data, int w, int h, int[] argb) {
        if (!cm.getColorSpace().isCS_sRGB() || cm.getRedMask() != 0xFF0000 || cm.getGreenMask() != 0xFF00 || cm.getBlueMask() != 0xFF)
            return false;
        boolean alpha = cm.hasAlpha();
        if (alpha && cm.getAlphaMask() != 0xFF000000) return false;
        int scan = sm.getScanlineStride();
        for (int y = 0; y < h; y++) {
            int i = y * scan, o = y * w;
            if (alpha) System.arraycopy(data, i, argb, o, w);
            else for (int x = 0; x < w; x++) argb[o + x] = 0xFF000000 | data[i + x];
        }
        return true;
    }
}
