package org.treps.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.treps.model.RgbaImage;

/**
 * Graded per-pixel comparison: every channel within {@code tolerance} (0..255) except for at most
 * {@code outlierFraction} of the pixels, which may differ up to {@code outlierTolerance} (pixels where a
 * float and a double evaluation fall on different sides of a cut-off such as n.l = 0). On failure writes
 * NAME-expected.png, NAME-actual.png and NAME-diff.png (differences times 8) under target/render-failures/.
 */
record ImageComparison(int tolerance, double outlierFraction, int outlierTolerance) {
    static final Path FAILURES = Path.of("target", "render-failures");

    /** @return null when the images agree, else a one-line description (after writing the PNGs) */
    String compare(String name, RgbaImage expected, RgbaImage actual) {
        if (expected.width() != actual.width() || expected.height() != actual.height())
            return name + ": size " + actual.width() + "x" + actual.height() + ", expected " + expected.width() + "x" + expected.height();
        int outliers = 0, worst = 0, worstX = 0, worstY = 0;
        boolean tooFar = false;
        for (int y = 0; y < expected.height(); y++)
            for (int x = 0; x < expected.width(); x++) {
                int d = maxChannelDifference(expected.argb(x, y), actual.argb(x, y));
                if (d > worst) { worst = d; worstX = x; worstY = y; }
                if (d > tolerance) outliers++;
                if (d > outlierTolerance) tooFar = true;
            }
        int allowed = (int) Math.floor(outlierFraction * expected.width() * expected.height());
        if (!tooFar && outliers <= allowed) return null;
        write(name, expected, actual);
        return name + ": " + outliers + " pixels differ by more than " + tolerance + " (allowed " + allowed + "), worst " + worst
                + " at " + worstX + "," + worstY + " expected #" + Integer.toHexString(expected.argb(worstX, worstY) & 0xffffff)
                + " got #" + Integer.toHexString(actual.argb(worstX, worstY) & 0xffffff) + "; see " + FAILURES.toAbsolutePath();
    }

    static int maxChannelDifference(int a, int b) {
        int d = 0;
        for (int shift = 0; shift <= 16; shift += 8) d = Math.max(d, Math.abs((a >> shift & 0xff) - (b >> shift & 0xff)));
        return d;
    }

    static void write(String name, RgbaImage expected, RgbaImage actual) {
        try {
            Files.createDirectories(FAILURES);
            ImageIO.write(toBuffered(expected), "png", FAILURES.resolve(name + "-expected.png").toFile());
            ImageIO.write(toBuffered(actual), "png", FAILURES.resolve(name + "-actual.png").toFile());
            RgbaImage diff = new RgbaImage(expected.width(), expected.height());
            for (int y = 0; y < expected.height(); y++)
                for (int x = 0; x < expected.width(); x++) {
                    int a = expected.argb(x, y), b = actual.argb(x, y), p = 0xff000000;
                    for (int shift = 0; shift <= 16; shift += 8)
                        p |= Math.min(255, 8 * Math.abs((a >> shift & 0xff) - (b >> shift & 0xff))) << shift;
                    diff.setArgb(x, y, p);
                }
            ImageIO.write(toBuffered(diff), "png", FAILURES.resolve(name + "-diff.png").toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static BufferedImage toBuffered(RgbaImage image) {
        BufferedImage b = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        b.setRGB(0, 0, image.width(), image.height(), image.pixels(), 0, image.width());
        return b;
    }

    /** Mean of the channels' average over a rectangle, 0..255. */
    static double meanBrightness(RgbaImage image, int x0, int y0, int x1, int y1) {
        double sum = 0;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) {
                int p = image.argb(x, y);
                sum += ((p >> 16 & 0xff) + (p >> 8 & 0xff) + (p & 0xff)) / 3.0;
            }
        return sum / ((x1 - x0) * (y1 - y0));
    }
}
