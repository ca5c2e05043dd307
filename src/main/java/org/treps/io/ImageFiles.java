package org.treps.io;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.Raster;
import java.awt.image.DataBufferInt;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Iterator;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.treps.model.BadInputException;
import org.treps.model.DeepImage;
import org.treps.model.RgbaImage;
import org.treps.model.Sizes;

/**
 * Reads images (PNG, JPEG, GIF, BMP) into {@link RgbaImage}s. The size in the file header is checked
 * against {@link Sizes} before any pixels are decoded, so a 100000x100000 header costs nothing.
 */
public final class ImageFiles {
    private ImageFiles() {}

    /** The decoded image as straight-alpha ARGB. */
    public static RgbaImage read(Path file) {
        RgbaImage png = readCommonPng(file);
        return png != null ? png : toRgba(readBuffered(file));
    }

    /** The common PNG layouts, decoded without ImageIO; null for any other file (or an unreadable one). */
    static RgbaImage readCommonPng(Path file) {
        byte[] all = pngBytes(file);
        return all == null ? null : PngDecoder.decode(all);
    }

    /**
     * An 8-bit RGB PNG (no palette, alpha or ICC profile) as its unfiltered rows: {@code rows[y * (1 + 3 width) + 1 + 3x + c]};
     * null for any other file, which {@link #read} or {@link #readBuffered} then take.
     */
    public static byte[] readRgb8Png(Path file, int width, int height) {
        byte[] all = pngBytes(file);
        PngDecoder.RgbRows rows = all == null ? null : PngDecoder.decodeRgb8(all);
        return rows != null && rows.width() == width && rows.height() == height ? rows.rows() : null;
    }

    /** A 16-bit gray PNG's samples, decoded without ImageIO; null for any other file (or an unreadable one). */
    static DeepImage readGray16Png(Path file) {
        byte[] all = pngBytes(file);
        return all == null ? null : PngDecoder.decodeGray16(all);
    }

    /** The whole file when it starts as a PNG does, else (or when it cannot be read) null. */
    private static byte[] pngBytes(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            byte[] head = in.readNBytes(8);
            if (!PngDecoder.isPng(head)) return null;
            long size = Files.size(file);
            if (size > Integer.MAX_VALUE - 16) return null;
            byte[] all = new byte[(int) size];
            System.arraycopy(head, 0, all, 0, head.length);
            int n = head.length + in.readNBytes(all, head.length, all.length - head.length);
            return n == all.length ? all : null;
        } catch (IOException | RuntimeException e) {
            return null;  // the ImageIO path names the problem
        }
    }

    /** The 8-bit colour of a 16-bit gray image, as {@link #toRgba} makes it of ImageIO's image of the same file. */
    static RgbaImage toRgba(DeepImage gray) {
        if (gray.bands() != 1) throw new IllegalArgumentException("not a gray image without alpha: " + gray);
        int n = gray.width() * gray.height();
        int[] argb = new int[n];
        for (int i = 0; i < n; i++) {
            int g = (int) ((gray.sample(i, 0) * 255L + 65535 / 2) / 65535);
            argb[i] = 0xFF000000 | g << 16 | g << 8 | g;
        }
        return new RgbaImage(gray.width(), gray.height(), argb);
    }

    /** Width and height from the header alone. */
    public static int[] size(Path file) {
        int[] png = pngHeaderSize(file);
        if (png != null) return png;
        try (ImageInputStream in = open(file)) {
            ImageReader reader = readerFor(file, in);
            try {
                reader.setInput(in, true, true);
                return new int[] {reader.getWidth(0), reader.getHeight(0)};
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            if (e instanceof BadInputException b) throw b;
            throw new BadInputException(file, "not a readable image (" + describe(e) + ")", e);
        }
    }

    /** A well-formed PNG header's size, read without ImageIO; null for anything else (ImageIO then reads it). */
    private static int[] pngHeaderSize(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            return PngDecoder.headerSize(in.readNBytes(PngDecoder.HEADER_BYTES));
        } catch (IOException | RuntimeException e) {
            return null;  // the ImageIO path names the problem
        }
    }

    /** The decoded image in its own pixel format (a 16-bit grayscale PNG stays 16-bit). */
    public static BufferedImage readBuffered(Path file) {
        try (ImageInputStream in = open(file)) {
            ImageReader reader = readerFor(file, in);
            try {
                reader.setInput(in, true, true);
                int w = reader.getWidth(0);
                int h = reader.getHeight(0);
                String problem = Sizes.problem(w, h);
                if (problem != null) throw new BadInputException(file, "image header declares " + problem);
                BufferedImage img = reader.read(0);
                if (img == null) throw new BadInputException(file, "the image decoder returned nothing");
                return img;
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            if (e instanceof BadInputException b) throw b;
            throw new BadInputException(file, "not a readable image, or truncated (" + describe(e) + ")", e);
        }
    }

    private static ImageInputStream open(Path file) throws IOException {
        if (!Files.isRegularFile(file)) {
            throw new BadInputException(file, Files.exists(file) ? "is not a regular file" : "file not found");
        }
        if (Files.size(file) == 0) throw new BadInputException(file, "the file is empty (0 bytes)");
        InputStream raw;
        try {
            raw = Files.newInputStream(file);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file, "file not found", e);
        }
        ImageInputStream in = ImageIO.createImageInputStream(raw);
        if (in == null) {
            raw.close();
            throw new BadInputException(file, "cannot open for reading");
        }
        return in;
    }

    private static ImageReader readerFor(Path file, ImageInputStream in) {
        Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
        if (!readers.hasNext())
            throw new BadInputException(file, "not an image in a format TRePS reads (PNG, JPEG, GIF, BMP)");
        return readers.next();
    }

    /**
     * Converts any BufferedImage to straight-alpha ARGB. Gray images are scaled sample by sample:
     * {@code getRGB} would treat their gray as linear light and brighten it (PNG gray 128 became 188).
     */
    public static RgbaImage toRgba(BufferedImage img) {
        int w = img.getWidth();
        int h = img.getHeight();
        int[] argb = new int[Sizes.pixelCount(w, h)];
        if (!RasterPixels.toArgb(img, argb) && !grayToRgba(img, argb)) img.getRGB(0, 0, w, h, argb, 0, w);
        return new RgbaImage(w, h, argb);
    }

    /** Fills {@code argb} from a gray (or gray + alpha) image; false when the image is not gray. */
    private static boolean grayToRgba(BufferedImage img, int[] argb) {
        ColorModel cm = img.getColorModel();
        if (!(cm instanceof ComponentColorModel) || cm.getColorSpace().getType() != ColorSpace.TYPE_GRAY) return false;
        Raster raster = img.getRaster();
        int bands = raster.getNumBands();
        if (bands != 1 && bands != 2) return false;
        if (cm.isAlphaPremultiplied()) return false;
        int w = img.getWidth();
        int h = img.getHeight();
        long grayMax = (1L << cm.getComponentSize(0)) - 1;
        long alphaMax = bands == 2 ? (1L << cm.getComponentSize(1)) - 1 : 1;
        int[] row = new int[w * bands];
        for (int y = 0; y < h; y++) {
            raster.getPixels(0, y, w, 1, row);
            for (int x = 0; x < w; x++) {
                int g = (int) ((row[x * bands] * 255L + grayMax / 2) / grayMax);
                int a = bands == 2 ? (int) ((row[x * bands + 1] * 255L + alphaMax / 2) / alphaMax) : 255;
                argb[y * w + x] = a << 24 | g << 16 | g << 8 | g;
            }
        }
        return true;
    }

    /**
     * The samples of an image with more than 8 bits a channel (16-bit gray, gray + alpha, RGB or RGBA PNG),
     * scaled to 0..65535; null for an image of 8 bits or fewer, or of a kind without plain samples (palette).
     */
    public static DeepImage deep(BufferedImage img) {
        ColorModel cm = img.getColorModel();
        if (!(cm instanceof ComponentColorModel) || cm.isAlphaPremultiplied()) return null;
        int type = cm.getColorSpace().getType();
        if (type != ColorSpace.TYPE_GRAY && type != ColorSpace.TYPE_RGB) return null;
        Raster raster = img.getRaster();
        int bands = raster.getNumBands();
        if (bands != cm.getNumComponents() || bands < 1 || bands > 4) return null;
        int bits = 0;
        for (int b = 0; b < bands; b++) bits = Math.max(bits, cm.getComponentSize(b));
        if (bits <= 8 || bits > 16) return null;
        int w = img.getWidth(), h = img.getHeight();
        char[] out = new char[Math.multiplyExact(w * h, bands)];
        int[] row = new int[w * bands];
        for (int y = 0; y < h; y++) {
            raster.getPixels(0, y, w, 1, row);
            for (int i = 0; i < row.length; i++) {
                long max = (1L << cm.getComponentSize(i % bands)) - 1;
                out[y * w * bands + i] = (char) ((row[i] * 65535L + max / 2) / max);
            }
        }
        return new DeepImage(w, h, bands, out);
    }

    /** An ARGB BufferedImage sharing nothing with {@code image}. */
    public static BufferedImage toBuffered(RgbaImage image) {
        BufferedImage out = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        int[] dst = ((DataBufferInt) out.getRaster().getDataBuffer()).getData();
        System.arraycopy(image.pixels(), 0, dst, 0, dst.length);
        return out;
    }

    /** Writes {@code image} as PNG through a temp file; never over one of {@code inputs}. */
    public static void writePng(RgbaImage image, Path target, Path... inputs) {
        writePng(toBuffered(image), target, inputs);
    }

    /** Writes {@code pixels} as PNG with {@code text} entries, through a temp file; never over one of {@code inputs}. */
    public static void writePng(PngEncoder.Pixels pixels, java.util.Map<String, String> text, Path target, Path... inputs) {
        AtomicFiles.write(target, temp -> {
            try (java.io.OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(temp), 1 << 16)) {
                PngEncoder.write(pixels, text, out);
            }
        }, inputs);
    }

    public static void writePng(BufferedImage image, Path target, Path... inputs) {
        AtomicFiles.write(target, temp -> {
            if (!ImageIO.write(image, "png", temp.toFile())) throw new IOException("no PNG writer for this image type");
        }, inputs);
    }

    private static String describe(Exception e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m;
    }
}
