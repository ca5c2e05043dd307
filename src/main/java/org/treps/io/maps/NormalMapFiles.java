package org.treps.io.maps;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.WritableRaster;
import java.awt.image.DataBufferUShort;
import java.awt.image.DataBuffer;
import java.awt.Transparency;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBufferInt;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Locale;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.treps.model.YAxis;
import org.treps.io.AtomicFiles;
import org.treps.io.InputFiles;
import org.treps.io.ImageFiles;
import org.treps.io.PngEncoder;
import org.treps.io.PngRgbRows;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.Sizes;
import org.w3c.dom.Node;

/**
 * Normal maps as RGB images: channel c = round((n + 1) / 2 * 255), so flat (0,0,1) is (128,128,255); or,
 * 16-bit PNG, c = round((n + 1) / 2 * 65535).
 * The Y convention (up = OpenGL, down = DirectX, where green is flipped) goes into a PNG tEXt entry
 * {@value #Y_KEYWORD} and into the file name the CLI suggests ({@code _normal_gl}, {@code _normal_dx}).
 * Imports undo the flip when that entry says down, and refuse images whose pixels are not unit normals.
 */
public final class NormalMapFiles {
    public static final String Y_KEYWORD = "NormalY";
    /** A pixel is "far from unit length" when its decoded length is off by more than this. */
    static final double LENGTH_TOLERANCE = 0.15;
    /** The share of far-off or inward pixels above which an image is refused. */
    static final double MAX_BAD_SHARE = 0.05;

    private NormalMapFiles() {}

    /** "painting_normal_gl.png" or "painting_normal_dx.png" next to {@code base} (its extension dropped). */
    public static Path suggestName(Path base, YAxis y) {
        String name = base.getFileName().toString();
        int dot = name.lastIndexOf('.');
        if (dot > 0) name = name.substring(0, dot);
        return base.resolveSibling(name + (y == YAxis.UP ? "_normal_gl" : "_normal_dx") + ".png");
    }

    /** Maps larger than this are not encoded ahead: their PNG would sit in memory until written. */
    static final long ENCODE_AHEAD_MAX_PIXELS = 4096L * 4096;

    /**
     * A normal map whose PNG is being encoded on a thread of its own, into memory, while the caller writes
     * something else (the height map): {@link #write()} then puts it in place. Nothing reaches the disk
     * before {@code write()}, so a failure of the caller's write in between leaves no normal map behind,
     * as when the two are written one after the other.
     */
    public static final class Pending {
        private final NormalMap map;
        private final Path target;
        private final YAxis y;
        private final int bits;
        private final Path[] inputs;
        /** Null when the map is written the plain way (not a PNG, a bad depth, too large). */
        private final java.util.concurrent.FutureTask<byte[]> png;

        private Pending(NormalMap map, Path target, YAxis y, int bits, Path[] inputs) {
            this.map = map;
            this.target = target;
            this.y = y;
            this.bits = bits;
            this.inputs = inputs.clone();
            boolean ahead = (bits == 8 || bits == 16) && MapFormat.of(target) == MapFormat.PNG
                    && (long) map.width() * map.height() <= ENCODE_AHEAD_MAX_PIXELS;
            if (!ahead) {
                png = null;
                return;
            }
            png = new java.util.concurrent.FutureTask<>(() -> {
                java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream(1 << 20);
                PngEncoder.write(bits == 16 ? pngPixels16(map, y) : pngPixels(map, y), conventionText(y), out);
                return out.toByteArray();
            });
            Thread t = new Thread(png, "treps-normal-map-encoder");
            t.setDaemon(true);
            t.start();
        }

        /** Writes the map to its target, atomically, with the same checks and errors as {@link NormalMapFiles#write}. */
        public void write() {
            if (png == null) {
                NormalMapFiles.write(map, target, y, bits, inputs);
                return;
            }
            byte[] bytes = join(png);
            InputFiles.of(inputs).refuse(target);
            AtomicFiles.write(target, temp -> Files.write(temp, bytes), inputs);
        }

        /** Stops waiting for the encoder; the map is not written. */
        public void discard() {
            if (png != null) png.cancel(true);
        }

        private static byte[] join(java.util.concurrent.FutureTask<byte[]> task) {
            try {
                return task.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while encoding a normal map", e);
            } catch (java.util.concurrent.ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof RuntimeException r) throw r;
                if (c instanceof Error err) throw err;
                throw new java.io.UncheckedIOException(c instanceof IOException io ? io : new IOException(c));
            }
        }
    }

    /** Starts encoding {@code map} for {@link #write(NormalMap, Path, YAxis, int, Path...)}; see {@link Pending}. */
    public static Pending encodeAhead(NormalMap map, Path target, YAxis y, int bits, Path... inputs) {
        return new Pending(map, target, y, bits, inputs);
    }

    /** Writes {@code map} (+y up) in convention {@code y} as an 8-bit image, atomically; never over one of {@code inputs}. */
    public static void write(NormalMap map, Path target, YAxis y, Path... inputs) {
        write(map, target, y, 8, inputs);
    }

    /**
     * Writes {@code map} (+y up) in convention {@code y}, atomically; never over one of {@code inputs}.
     * {@code bits} is 8 or 16 (16 only as PNG: RGB with 16 bits a channel, c = round((n + 1) / 2 * 65535)).
     */
    public static void write(NormalMap map, Path target, YAxis y, int bits, Path... inputs) {
        InputFiles.of(inputs).refuse(target);
        MapFormat format = MapFormat.of(target);
        if (bits != 8 && bits != 16) throw new BadInputException(target, "normal maps are 8 or 16 bits, not " + bits);
        if (bits == 16 && format != MapFormat.PNG)
            throw new BadInputException(target, "16-bit normal maps need PNG; " + format + " holds 8 bits");
        if (format == MapFormat.PNG) {
            ImageFiles.writePng(bits == 16 ? pngPixels16(map, y) : pngPixels(map, y), conventionText(y), target, inputs);
            return;
        }
        BufferedImage img = toImage(map, y);
        AtomicFiles.write(target, temp -> {
            if (!ImageIO.write(img, format.imageIoName, temp.toFile())) throw new IOException("no " + format + " writer for RGB");
        }, inputs);
    }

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

    /** The tEXt entries that record the convention (read back by {@link #recordedConvention}). */
    static java.util.Map<String, String> conventionText(YAxis y) {
        java.util.Map<String, String> text = new java.util.LinkedHashMap<>();
        text.put(Y_KEYWORD, y.name().toLowerCase(Locale.ROOT));
        text.put("Comment", y == YAxis.UP
                ? "TRePS normal map: +Y up (OpenGL), RGB = (n + 1) / 2"
                : "TRePS normal map: +Y down (DirectX), RGB = (n + 1) / 2");
        return text;
    }

    /** {@code map} encoded in convention {@code y} with {@code bits} (8 or 16) a channel, for writers that embed it (GLB). */
    public static BufferedImage toImage(NormalMap map, YAxis y, int bits) {
        return bits == 16 ? toImage16(map, y) : toImage(map, y);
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


    static int encode16(float v) {
        int c = (int) Math.round((v + 1) * 32767.5);
        return c < 0 ? 0 : Math.min(c, 65535);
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

    /** The convention recorded in a PNG's tEXt entry, or null when the file records none. */
    public static YAxis recordedConvention(Path file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(Files.newInputStream(file))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) return null;
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, false);
                IIOMetadata meta = reader.getImageMetadata(0);
                if (meta == null || !java.util.Arrays.asList(meta.getMetadataFormatNames()).contains("javax_imageio_png_1.0")) return null;
                return find(meta.getAsTree("javax_imageio_png_1.0"));
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    private static YAxis find(Node node) {
        if ("tEXtEntry".equals(node.getNodeName()) && node instanceof IIOMetadataNode e && Y_KEYWORD.equals(e.getAttribute("keyword"))) {
            String v = e.getAttribute("value").trim().toLowerCase(Locale.ROOT);
            if (v.startsWith("up")) return YAxis.UP;
            if (v.startsWith("down")) return YAxis.DOWN;
        }
        for (Node c = node.getFirstChild(); c != null; c = c.getNextSibling()) {
            YAxis y = find(c);
            if (y != null) return y;
        }
        return null;
    }

    /**
     * Imports a normal map for a painting of {@code width x height}. Its Y convention is the one its PNG
     * records, else {@code assumed}. Refuses a map of another size, and an image that is not a normal map:
     * more than 5% of the pixels decode to vectors whose length is off 1 by more than 15%, or point into
     * the canvas (z < 0). The message says which check failed.
     */
    public static NormalMap read(Path file, int width, int height, YAxis assumed) {
        Rows rows = held(file, width, height, assumed);
        float[] xyz = new float[3 * Sizes.pixelCount(width, height)];
        // one pass: the vectors and the checks' counts together
        long[] counts = new long[2];
        rows.decode(0, height, xyz, counts);
        rows.refuse(file, counts);
        return new NormalMap(width, height, xyz);
    }

    /**
     * The normal map {@link #read} would give, checked as it checks it, but held as its file's samples (3 bytes a
     * pixel at 8 bits, against 12 for the unit vectors) and decoded a band of rows at a time, for a canvas too large to
     * hold as vectors (the web page of a 16k painting: docs/performance.md).
     */
    public static Rows open(Path file, int width, int height, YAxis assumed) {
        Rows rows = held(file, width, height, assumed);
        rows.check(file, rows.samples);
        return rows;
    }

    /** The samples of {@link #open}, not yet checked. */
    private static Rows held(Path file, int width, int height, YAxis assumed) {
        YAxis y = convention(file, width, height, assumed);
        // an 8-bit RGB PNG's own rows, 3 bytes a pixel, are the samples ImageIO gives, without its image and an ARGB copy beside them
        byte[] rgb8 = ImageFiles.readRgb8Png(file, width, height);
        Channels channels = rgb8 != null ? new Channels(rgb8, 1 + 3 * width, 1) : Channels.of(ImageFiles.readBuffered(file));
        Samples samples = (row, rgb) -> {
            int[] c = new int[3];
            for (int x = 0; x < width; x++) {
                channels.get(x, row, c);
                rgb[3 * x] = c[0];
                rgb[3 * x + 1] = c[1];
                rgb[3 * x + 2] = c[2];
            }
        };
        return new Rows(samples, channels.max, width, height, y);
    }

    /**
     * As {@link #open}, but an 8-bit RGB PNG is not held at all: it is read from its file twice, row by row, once to
     * check it and once, top to bottom, as {@link Rows#decode} asks (io.PngRgbRows); any other file is held as open holds it.
     */
    public static Rows stream(Path file, int width, int height, YAxis assumed) {
        YAxis y = convention(file, width, height, assumed);
        PngRgbRows check = PngRgbRows.open(file);
        if (check == null || check.width() != width || check.height() != height) {
            if (check != null) check.close();
            return open(file, width, height, assumed);
        }
        try (check) {
            Samples rows = sequential(check);
            new Rows(rows, 255, width, height, y).check(file, rows);
        }
        PngRgbRows again = PngRgbRows.open(file);
        if (again == null) throw new BadInputException(file, "could not be read a second time");
        return new Rows(sequential(again), 255, width, height, y);
    }

    private static Samples sequential(PngRgbRows png) {
        byte[] row = new byte[3 * png.width()];
        int[] next = {0};
        return (y, rgb) -> {
            if (y != next[0]) throw new IllegalStateException("rows of a streamed normal map go top to bottom: asked for " + y + " after " + (next[0] - 1));
            png.next(row, 0);
            for (int i = 0; i < row.length; i++) rgb[i] = row[i] & 0xFF;
            next[0]++;
        };
    }

    private static YAxis convention(Path file, int width, int height, YAxis assumed) {
        int[] size = ImageFiles.size(file);
        if (size[0] != width || size[1] != height)
            throw new BadInputException(file, "normal map is " + size[0] + "x" + size[1] + " but the painting is " + width + "x" + height);
        YAxis recorded = recordedConvention(file);
        return recorded != null ? recorded : assumed;
    }

    /** A row's red, green and blue samples, 3 ints a pixel. */
    private interface Samples {
        void row(int y, int[] rgb);
    }

    /** A normal map's samples, decoded to unit vectors a band of rows at a time (see {@link #open}, {@link #stream}). */
    public static final class Rows {
        private final Samples samples;
        private final int max, width, height;
        private final float sy;
        private final int[] row;

        private Rows(Samples samples, int max, int width, int height, YAxis y) {
            this.samples = samples;
            this.max = max;
            this.width = width;
            this.height = height;
            this.sy = y == YAxis.UP ? 1f : -1f;
            this.row = new int[3 * width];
        }

        public int width() { return width; }
        public int height() { return height; }

        /** The unit vectors of rows [y0, y1), x, y, z a pixel, into {@code xyz} from its start. */
        public void decode(int y0, int y1, float[] xyz) {
            decode(y0, y1, xyz, null);
        }

        /** As {@link #decode(int, int, float[])}, adding the pixels far from unit length and those pointing inward to {@code counts} (null: not counted). */
        private void decode(int y0, int y1, float[] xyz, long[] counts) {
            for (int y = y0, o = 0; y < y1; y++, o += 3 * width) {
                samples.row(y, row);
                vectors(row, xyz, o, counts);
            }
        }

        /** One row's samples to unit vectors at {@code xyz[o ..]}, counting as {@link #decode(int, int, float[], long[])} does. */
        private void vectors(int[] rgb, float[] xyz, int o, long[] counts) {
            for (int x = 0; x < width; x++, o += 3) {
                float nx = NormalMapFiles.decode(rgb[3 * x], max), ny = NormalMapFiles.decode(rgb[3 * x + 1], max), nz = NormalMapFiles.decode(rgb[3 * x + 2], max);
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (counts != null) {
                    if (Math.abs(len - 1) > LENGTH_TOLERANCE) counts[0]++;
                    if (nz < 0) counts[1]++;
                }
                if (len < 1e-6) {
                    nx = 0;
                    ny = 0;
                    nz = 1;
                    len = 1;
                }
                xyz[o] = (float) (nx / len);
                xyz[o + 1] = (float) (sy * ny / len);
                xyz[o + 2] = (float) (nz / len);
            }
        }

        /** Refuses an image that is not a normal map (see {@link #read}), reading every row of {@code rows}. */
        private void check(Path file, Samples rows) {
            long[] counts = new long[2];
            int[] rgb = new int[3 * width];
            float[] scratch = new float[3 * width];
            for (int y = 0; y < height; y++) {
                rows.row(y, rgb);
                vectors(rgb, scratch, 0, counts);
            }
            refuse(file, counts);
        }

        private void refuse(Path file, long[] counts) {
            long farOff = counts[0], inward = counts[1];
            double n = (double) width * height;
            if (farOff > MAX_BAD_SHARE * n)
                throw new BadInputException(file, String.format(Locale.ROOT,
                        "not a normal map: %.0f%% of the pixels decode to vectors whose length is far from 1 (unit-length check failed)", 100 * farOff / n));
            if (inward > MAX_BAD_SHARE * n)
                throw new BadInputException(file, String.format(Locale.ROOT,
                        "not a normal map: %.0f%% of the pixels point into the canvas, blue below 128 (direction check failed)", 100 * inward / n));
        }
    }

    static float decode(int c) {
        return c / 127.5f - 1f;
    }

    /** A channel value of {@code max} (255 for 8 bits, 65535 for 16) to -1..1. */
    static float decode(int c, int max) {
        return max == 255 ? decode(c) : c / (max / 2f) - 1f;
    }

    /**
     * Red, green and blue of an image at their own depth: a 16-bit RGB PNG keeps its 16 bits (ImageFiles.read
     * would cut them to 8); palette and grey images go through ARGB at 8 bits.
     */
    private static final class Channels {
        final int max;
        private final java.awt.image.Raster raster;
        /** 8-bit red, green, blue a pixel, rows {@link #stride} bytes apart from {@link #offset} (a quarter less to hold than ARGB). */
        private final byte[] rgb;
        private final int stride, offset;
        private final int[] pixel;

        private Channels(int max, java.awt.image.Raster raster, org.treps.model.RgbaImage argb) {
            this.max = max;
            this.raster = raster;
            this.stride = argb == null ? 0 : 3 * argb.width();
            this.offset = 0;
            this.rgb = argb == null ? null : packed(argb.pixels());
            this.pixel = raster == null ? null : new int[raster.getNumBands()];
        }

        /** 8-bit samples as rows of {@code stride} bytes, the first pixel's red at {@code offset}. */
        private Channels(byte[] rgb, int stride, int offset) {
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

        static Channels of(BufferedImage image) {
            java.awt.image.ColorModel cm = image.getColorModel();
            if (cm instanceof java.awt.image.ComponentColorModel && cm.getNumColorComponents() == 3
                    && cm.getColorSpace().getType() == java.awt.color.ColorSpace.TYPE_RGB && cm.getComponentSize(0) > 8)
                return new Channels((1 << cm.getComponentSize(0)) - 1, image.getRaster(), null);
            return new Channels(255, null, ImageFiles.toRgba(image));
        }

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
}
