package org.treps.io.capture;

import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DirectColorModel;
import java.awt.image.Raster;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.treps.capture.PhotoSet;
import org.treps.capture.PhotometricFit;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;

/**
 * The photos of a capture as linear light: 8-bit and 16-bit PNG, TIFF and JPEG, gray or colour, decoded through
 * ImageIO and linearised through the sRGB curve (or taken as linear, for a RAW developed without a tone curve).
 * 16-bit files keep their 16 bits: the samples are kept as decoded (an 8-bit one scaled to 16) and linearised as
 * each row is read, through a 65536-entry table. The set is held decoded (6 bytes a pixel) when it fits the
 * share of the heap given; otherwise every photo is decoded again on each of the fit's passes, so a set far
 * larger than memory still runs. Sizes are checked from the headers before anything is decoded.
 */
public final class LinearPhotos implements PhotoSet {
    /** How the photos' samples relate to light. */
    public enum Encoding { SRGB, LINEAR }

    private static final float[] SRGB16 = new float[65536], LINEAR16 = new float[65536];
    static {
        for (int i = 0; i < 65536; i++) {
            SRGB16[i] = (float) srgbToLinear(i / 65535.0);
            LINEAR16[i] = i / 65535f;
        }
    }

    private final List<Path> files;
    private final int width, height;
    private final Encoding encoding;
    /** Per photo, its samples: a char[] on the 16-bit scale, or an 8-bit PNG's unfiltered rows as a byte[]. */
    private final Object[] cache;
    private final float[] lut, lut8;

    /**
     * @param cacheBytes the most the decoded set may take in memory; 0 streams every time
     * @throws BadInputException for fewer than 3 photos, a photo missing or unreadable, or photos of different sizes
     */
    public LinearPhotos(List<Path> files, Encoding encoding, long cacheBytes) {
        if (files.size() < 3)
            throw new BadInputException(files.isEmpty() ? null : files.get(0).toAbsolutePath().getParent(),
                    "photometric stereo needs at least 3 photos under different lights, got " + files.size());
        this.files = List.copyOf(files);
        this.encoding = encoding;
        lut = encoding == Encoding.LINEAR ? LINEAR16 : SRGB16;
        lut8 = new float[256];
        for (int v = 0; v < 256; v++) lut8[v] = lut[v * 257];
        int[] first = ImageFiles.size(files.get(0));
        for (Path f : files) {
            int[] s = ImageFiles.size(f);
            if (s[0] != first[0] || s[1] != first[1])
                throw new BadInputException(f, "photo is " + s[0] + "x" + s[1] + " but " + files.get(0).getFileName() + " is " + first[0] + "x" + first[1]
                        + "; every photo of a capture must come from the same fixed camera");
        }
        width = first[0];
        height = first[1];
        long need = 6L * width * height * files.size();
        cache = need <= cacheBytes ? new Object[files.size()] : null;
    }

    /** What holding the whole set decoded costs, bytes. */
    public static long cachedBytes(int photos, int width, int height) { return 6L * width * height * photos; }

    @Override public int count() { return files.size(); }
    @Override public int width() { return width; }
    @Override public int height() { return height; }
    public List<Path> files() { return files; }
    public boolean cached() { return cache != null; }
    @Override public boolean held() { return cache != null; }

    @Override public Photo photo(int k) {
        Object decoded = cache != null && cache[k] != null ? cache[k] : decode(k);
        if (cache != null) cache[k] = decoded;
        if (decoded instanceof byte[] rows) {
            float[] table = lut8;
            int stride = 1 + 3 * width, w = width;
            return new Photo() {
                @Override public void row(int y, float[] rgb) {
                    int o = y * stride + 1;
                    for (int i = 0; i < 3 * w; i++) rgb[i] = table[rows[o + i] & 0xFF];
                }

                @Override public void row(int y, float[] red, float[] green, float[] blue) {
                    for (int x = 0, o = y * stride + 1; x < w; x++, o += 3) {
                        red[x] = table[rows[o] & 0xFF]; green[x] = table[rows[o + 1] & 0xFF]; blue[x] = table[rows[o + 2] & 0xFF];
                    }
                }
            };
        }
        char[] samples = (char[]) decoded;
        float[] table = lut;
        int w = width;
        return new Photo() {
            @Override public void row(int y, float[] rgb) {
                int o = 3 * y * w;
                for (int i = 0; i < 3 * w; i++) rgb[i] = table[samples[o + i]];
            }

            @Override public void row(int y, float[] red, float[] green, float[] blue) {
                for (int x = 0, o = 3 * y * w; x < w; x++, o += 3) {
                    red[x] = table[samples[o]]; green[x] = table[samples[o + 1]]; blue[x] = table[samples[o + 2]];
                }
            }
        };
    }

    /**
     * Photo k's samples: an 8-bit RGB PNG's unfiltered rows as they come from the decoder (half the memory, and no
     * ARGB image built and taken apart again: a tenth of a capture's CPU), anything else as RGB on a 16-bit scale.
     */
    private Object decode(int k) {
        Path file = files.get(k);
        if (isEightBitPng(file)) {
            byte[] rows = ImageFiles.readRgb8Png(file, width, height);
            if (rows != null) return checkedRgb8(file, rows);
            return fromArgb(file, ImageFiles.read(file));
        }
        BufferedImage img = ImageFiles.readBuffered(file);
        if (img.getWidth() != width || img.getHeight() != height)
            throw new BadInputException(file, "decodes to " + img.getWidth() + "x" + img.getHeight() + " but its header said " + width + "x" + height);
        char[] out = new char[3 * width * height];
        Raster r = img.getRaster();
        boolean direct = (img.getColorModel() instanceof ComponentColorModel || img.getColorModel() instanceof DirectColorModel)
                && (r.getNumBands() == 1 || r.getNumBands() == 2 || r.getNumBands() >= 3);
        int bits = Math.min(16, img.getColorModel().getComponentSize(0));
        double scale = 65535.0 / ((1 << bits) - 1);
        int bands = r.getNumBands();
        int[] row = new int[width * bands];
        long clipped = 0;
        for (int y = 0; y < height; y++) {
            int o = 3 * y * width;
            if (direct) {
                r.getPixels(0, y, width, 1, row);
                int colour = bands >= 3 ? 3 : 1;
                for (int x = 0; x < width; x++) {
                    boolean clip = false;
                    for (int c = 0; c < 3; c++) {
                        int s = (int) Math.min(65535, Math.round(row[x * bands + (colour == 3 ? c : 0)] * scale));
                        clip |= lut[s] >= PhotometricFit.SATURATED;
                        out[o + 3 * x + c] = (char) s;
                    }
                    if (clip) clipped++;
                }
            } else {   // palettes and the like: through their 8-bit colour
                for (int x = 0; x < width; x++) {
                    int argb = img.getRGB(x, y);
                    boolean clip = false;
                    for (int c = 0; c < 3; c++) {
                        int s = ((argb >> (16 - 8 * c)) & 0xFF) * 257;
                        clip |= lut[s] >= PhotometricFit.SATURATED;
                        out[o + 3 * x + c] = (char) s;
                    }
                    if (clip) clipped++;
                }
            }
        }
        if (clipped == (long) width * height)
            throw new BadInputException(file, "is saturated everywhere (every pixel at white); shorten the exposure or dim the lamp");
        return out;
    }

    /** An 8-bit PNG, which the project's own decoder reads at twice ImageIO's speed (bit depth is byte 24 of the file). */
    private static boolean isEightBitPng(Path file) {
        try (java.io.InputStream in = java.nio.file.Files.newInputStream(file)) {
            byte[] head = in.readNBytes(26);
            return head.length == 26 && (head[0] & 0xFF) == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G' && head[24] == 8 && head[25] != 3;
        } catch (java.io.IOException e) {
            return false;   // ImageIO names the problem
        }
    }

    /** The rows, once it is known that not every pixel is clipped. */
    private byte[] checkedRgb8(Path file, byte[] rows) {
        int clippedFrom = clippedFrom8();
        int stride = 1 + 3 * width;
        for (int y = 0; y < height; y++)
            for (int i = y * stride + 1, end = i + 3 * width; i < end; i += 3)
                if ((rows[i] & 0xFF) < clippedFrom && (rows[i + 1] & 0xFF) < clippedFrom && (rows[i + 2] & 0xFF) < clippedFrom) return rows;
        throw new BadInputException(file, "is saturated everywhere (every pixel at white); shorten the exposure or dim the lamp");
    }

    /** The smallest 8-bit sample that reads as clipped once linearised. */
    private int clippedFrom8() {
        int clippedFrom = 255;
        while (clippedFrom > 0 && lut[(clippedFrom - 1) * 257] >= PhotometricFit.SATURATED) clippedFrom--;
        return clippedFrom;
    }

    private char[] fromArgb(Path file, org.treps.model.RgbaImage img) {
        if (img.width() != width || img.height() != height)
            throw new BadInputException(file, "decodes to " + img.width() + "x" + img.height() + " but its header said " + width + "x" + height);
        int[] px = img.pixels();
        char[] out = new char[3 * px.length];
        int clippedFrom = clippedFrom8();
        boolean allClipped = true;
        for (int i = 0; i < px.length; i++) {
            int p = px[i], r = (p >> 16) & 0xFF, g = (p >> 8) & 0xFF, b = p & 0xFF;
            out[3 * i] = (char) (r * 257); out[3 * i + 1] = (char) (g * 257); out[3 * i + 2] = (char) (b * 257);
            allClipped &= r >= clippedFrom || g >= clippedFrom || b >= clippedFrom;
        }
        if (allClipped) throw new BadInputException(file, "is saturated everywhere (every pixel at white); shorten the exposure or dim the lamp");
        return out;
    }

    static double srgbToLinear(double v) {
        return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
    }

    static double linearToSrgb(double v) {
        v = Math.max(0, Math.min(1, v));
        return v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
    }

    @Override public String toString() {
        return String.format(Locale.ROOT, "%d photos of %dx%d%s", files.size(), width, height, cache != null ? ", held decoded" : ", streamed");
    }
}
