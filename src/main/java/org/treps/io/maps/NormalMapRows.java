package org.treps.io.maps;

import java.nio.file.Path;
import java.util.Locale;
import org.treps.io.ImageFiles;
import org.treps.io.PngRgbRows;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.Sizes;
import org.treps.model.YAxis;

/**
 * A normal map file's samples, decoded to unit vectors a band of rows at a time, for a canvas too large to hold
 * as vectors (the web page of a 16k painting: docs/performance.md). Made by {@link NormalMapFiles#open} and
 * {@link NormalMapFiles#stream}; also the checks that refuse an image that is not a normal map.
 */
public final class NormalMapRows {
    /** A pixel is "far from unit length" when its decoded length is off by more than this. */
    static final double LENGTH_TOLERANCE = 0.15;
    /** The share of far-off or inward pixels above which an image is refused. */
    static final double MAX_BAD_SHARE = 0.05;

    /** A row's red, green and blue samples, 3 ints a pixel. */
    private interface Samples {
        void row(int y, int[] rgb);
    }

    private final Samples samples;
    private final int max, width, height;
    private final float sy;
    private final int[] row;

    private NormalMapRows(Samples samples, int max, int width, int height, YAxis y) {
        this.samples = samples;
        this.max = max;
        this.width = width;
        this.height = height;
        this.sy = y == YAxis.UP ? 1f : -1f;
        this.row = new int[3 * width];
    }

    /** The samples of {@link NormalMapFiles#open}, not yet checked. */
    static NormalMapRows held(Path file, int width, int height, YAxis assumed) {
        YAxis y = convention(file, width, height, assumed);
        // an 8-bit RGB PNG's own rows, 3 bytes a pixel, are the samples ImageIO gives, without its image and an ARGB copy beside them
        byte[] rgb8 = ImageFiles.readRgb8Png(file, width, height);
        ImageChannels channels = rgb8 != null ? new ImageChannels(rgb8, 1 + 3 * width, 1) : ImageChannels.of(ImageFiles.readBuffered(file));
        Samples samples = (row, rgb) -> {
            int[] c = new int[3];
            for (int x = 0; x < width; x++) {
                channels.get(x, row, c);
                rgb[3 * x] = c[0];
                rgb[3 * x + 1] = c[1];
                rgb[3 * x + 2] = c[2];
            }
        };
        return new NormalMapRows(samples, channels.max, width, height, y);
    }

    /** See {@link NormalMapFiles#open}. */
    static NormalMapRows checked(Path file, int width, int height, YAxis assumed) {
        NormalMapRows rows = held(file, width, height, assumed);
        rows.check(file, rows.samples);
        return rows;
    }

    /** See {@link NormalMapFiles#stream}. */
    static NormalMapRows streamed(Path file, int width, int height, YAxis assumed) {
        YAxis y = convention(file, width, height, assumed);
        PngRgbRows check = PngRgbRows.open(file);
        if (check == null || check.width() != width || check.height() != height) {
            if (check != null) check.close();
            return checked(file, width, height, assumed);
        }
        try (check) {
            Samples rows = sequential(check);
            new NormalMapRows(rows, 255, width, height, y).check(file, rows);
        }
        PngRgbRows again = PngRgbRows.open(file);
        if (again == null) throw new BadInputException(file, "could not be read a second time");
        return new NormalMapRows(sequential(again), 255, width, height, y);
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
        YAxis recorded = NormalMapConvention.recorded(file);
        return recorded != null ? recorded : assumed;
    }

    public int width() { return width; }
    public int height() { return height; }

    /** The unit vectors of rows [y0, y1), x, y, z a pixel, into {@code xyz} from its start. */
    public void decode(int y0, int y1, float[] xyz) {
        decode(y0, y1, xyz, null);
    }

    /** Every row as a normal map, refused as {@link NormalMapFiles#read} says; the vectors and the checks' counts in one pass. */
    NormalMap whole(Path file) {
        float[] xyz = new float[3 * Sizes.pixelCount(width, height)];
        long[] counts = new long[2];
        decode(0, height, xyz, counts);
        refuse(file, counts);
        return new NormalMap(width, height, xyz);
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
            float nx = NormalMapPixels.decode(rgb[3 * x], max), ny = NormalMapPixels.decode(rgb[3 * x + 1], max),
                    nz = NormalMapPixels.decode(rgb[3 * x + 2], max);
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

    /** Refuses an image that is not a normal map (see {@link NormalMapFiles#read}), reading every row of {@code rows}. */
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
