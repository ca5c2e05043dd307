package org.treps.painterly;

import java.nio.file.Path;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/** The bundled sample photos (samples/photos), scaled down so a painting takes well under a second. */
final class TestPhotos {
    static final Path FOLDER = Path.of("samples", "photos");

    private TestPhotos() {}

    static RgbaImage photo(String name, int width) {
        return PainterlyRenderer.resize(ImageFiles.read(FOLDER.resolve(name)), width);
    }

    /** Mean over pixels and channels of |a - b|, in 8-bit levels. */
    static double meanAbsoluteDifference(RgbaImage a, RgbaImage b) {
        int[] pa = a.pixels(), pb = b.pixels();
        long sum = 0;
        for (int i = 0; i < pa.length; i++) {
            for (int shift = 0; shift <= 16; shift += 8)
                sum += Math.abs(((pa[i] >>> shift) & 0xFF) - ((pb[i] >>> shift) & 0xFF));
        }
        return sum / (3.0 * pa.length);
    }

    /** The image every pixel of which is the mean colour of {@code photo}: the best a single flat colour can do. */
    static RgbaImage meanColour(RgbaImage photo) {
        float[] mean = ColourPlanes.of(photo).mean();
        int argb = 0xFF000000 | ColourPlanes.level(mean[0]) << 16 | ColourPlanes.level(mean[1]) << 8 | ColourPlanes.level(mean[2]);
        int[] px = new int[photo.pixels().length];
        java.util.Arrays.fill(px, argb);
        return new RgbaImage(photo.width(), photo.height(), px);
    }

    /** Luminance of straight-alpha ARGB pixels (Rec. 601). */
    static float[] luminance(RgbaImage image) {
        int[] px = image.pixels();
        float[] y = new float[px.length];
        for (int i = 0; i < px.length; i++)
            y[i] = 0.299f * ((px[i] >>> 16) & 0xFF) + 0.587f * ((px[i] >>> 8) & 0xFF) + 0.114f * (px[i] & 0xFF);
        return y;
    }
}
