package org.treps.io.maps;

import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.treps.io.AtomicFiles;
import org.treps.io.InputFiles;
import org.treps.io.ImageFiles;
import org.treps.io.PngEncoder;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;

/**
 * Height maps as grayscale images: 8-bit (PNG, JPEG, GIF) or 16-bit PNG, which keeps the detail of thick
 * paint that the seed's 0..255 lost. Heights 0..1 map to 0..max linearly, rounded to nearest.
 */
public final class HeightMapFiles {
    private HeightMapFiles() {}

    /** Writes {@code map} atomically; {@code bits} is 8 or 16 (16 only as PNG); never over one of {@code inputs}. */
    public static void write(HeightMap map, Path target, int bits, Path... inputs) {
        InputFiles.of(inputs).refuse(target);   // before any check of the name: the worse mistake first
        MapFormat format = MapFormat.of(target);
        if (bits != 8 && bits != 16) throw new BadInputException(target, "height maps are 8 or 16 bits, not " + bits);
        if (bits == 16 && format != MapFormat.PNG)
            throw new BadInputException(target, "16-bit height maps need PNG; " + format + " holds 8 bits");
        if (format == MapFormat.PNG) {
            ImageFiles.writePng(pngPixels(map, bits), java.util.Map.of(), target, inputs);
            return;
        }
        BufferedImage img = toImage(map, bits);
        AtomicFiles.write(target, temp -> {
            if (!ImageIO.write(img, format.imageIoName, temp.toFile()))
                throw new IOException("no " + format + " writer for a " + bits + "-bit gray image");
        }, inputs);
    }

    /** The samples {@link #toImage} holds, big-endian, for the PNG encoder. */
    static PngEncoder.Pixels pngPixels(HeightMap map, int bits) {
        float[] d = map.data();
        int max = bits == 16 ? 65535 : 255;
        byte[] out = new byte[d.length * (bits / 8)];
        for (int i = 0; i < d.length; i++) {
            float v = d[i];
            int s = Math.round((v < 0 ? 0 : (v > 1 ? 1 : v)) * max);
            if (bits == 16) {
                out[2 * i] = (byte) (s >>> 8);
                out[2 * i + 1] = (byte) s;
            } else {
                out[i] = (byte) s;
            }
        }
        return new PngEncoder.Pixels(map.width(), map.height(), 1, bits / 8, out);
    }

    static BufferedImage toImage(HeightMap map, int bits) {
        int w = map.width(), h = map.height();
        BufferedImage img = new BufferedImage(w, h, bits == 16 ? BufferedImage.TYPE_USHORT_GRAY : BufferedImage.TYPE_BYTE_GRAY);
        WritableRaster raster = img.getRaster();
        int max = bits == 16 ? 65535 : 255;
        float[] d = map.data();
        int[] row = new int[w];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                float v = d[y * w + x];
                row[x] = Math.round((v < 0 ? 0 : (v > 1 ? 1 : v)) * max);
            }
            raster.setSamples(0, y, w, 1, 0, row);
        }
        return img;
    }

    /**
     * Imports a height map for a painting of {@code width x height}: a gray image (8 or 16 bits) or a
     * colour one (the average of R, G, B). Refuses a map of another size before decoding its pixels.
     */
    public static HeightMap read(Path file, int width, int height) {
        Rows rows = open(file, width, height);
        float[] out = new float[width * height];
        rows.decode(0, height, out);
        return new HeightMap(width, height, out);
    }

    /**
     * The height map {@link #read} would give, held as its file's samples (a 16-bit gray image: 2 bytes a pixel,
     * against a float's 4) and decoded a band of rows at a time, for a canvas too large to hold as floats beside its
     * other maps (the web page of a 16k painting: docs/performance.md). A colour image is averaged at once, as read does.
     */
    public static Rows open(Path file, int width, int height) {
        int[] size = ImageFiles.size(file);
        if (size[0] != width || size[1] != height)
            throw new BadInputException(file, "height map is " + size[0] + "x" + size[1] + " but the painting is " + width + "x" + height);
        BufferedImage img = ImageFiles.readBuffered(file);
        Raster r = img.getRaster();
        boolean gray = r.getNumBands() <= 2 && img.getColorModel().getColorSpace().getType() == java.awt.color.ColorSpace.TYPE_GRAY;
        if (gray) return new Rows(width, r, (1 << img.getColorModel().getComponentSize(0)) - 1, null);
        int[] argb = ImageFiles.toRgba(img).pixels();
        float[] out = new float[width * height];
        for (int i = 0; i < argb.length; i++) {
            int p = argb[i];
            out[i] = (((p >> 16) & 0xFF) + ((p >> 8) & 0xFF) + (p & 0xFF)) / (3f * 255f);
        }
        return new Rows(width, null, 0, out);
    }

    /** A height map's samples, decoded to heights a band of rows at a time (see {@link #open}). */
    public static final class Rows {
        private final int width;
        private final Raster gray;
        private final double max;
        private final float[] heights;

        private Rows(int width, Raster gray, double max, float[] heights) {
            this.width = width;
            this.gray = gray;
            this.max = max;
            this.heights = heights;
        }

        /** The heights of rows [y0, y1) into {@code out} from its start. */
        public void decode(int y0, int y1, float[] out) {
            if (heights != null) {
                System.arraycopy(heights, y0 * width, out, 0, (y1 - y0) * width);
                return;
            }
            int[] row = new int[width];
            for (int y = y0; y < y1; y++) {
                gray.getSamples(0, y, width, 1, 0, row);
                for (int x = 0, o = (y - y0) * width; x < width; x++) out[o + x] = (float) (row[x] / max);
            }
        }
    }
}
