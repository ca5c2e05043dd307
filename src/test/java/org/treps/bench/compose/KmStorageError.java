package org.treps.bench.compose;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.compose.colour.DeltaE;
import org.treps.compose.colour.FloatKmCanvas;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * What the Kubelka-Munk canvas's 16-bit storage does to the colours: each painting's strokes composited over white
 * by {@code --colour-mix km} (16-bit codes) and by the 17-float reference ({@link FloatKmCanvas}) in one pass, then
 * per pixel CIEDE2000 and CIE76 between the two 8-bit images, and how many pixels differ in any channel; then the
 * same CIEDE2000 between the colours before rounding to 8 bits, which is the storage's own share. Prints two lines a
 * painting. docs/colour.md quotes it. Run:
 * {@code java -cp target/classes:target/test-classes:$(cat cp.txt) org.treps.bench.compose.KmStorageError [PAINTING ...]}
 * (default: the four bundled samples).
 */
public final class KmStorageError {
    private static final String[] SAMPLES = {"samples/astronaut-strokes", "samples/astronaut-dabs", "samples/chelsea-strokes", "samples/coffee-strokes"};

    private KmStorageError() {}

    public static void main(String[] args) {
        for (String folder : args.length > 0 ? args : SAMPLES) {
            Painting p = PaintingFiles.open(Path.of(folder));
            ColourCanvas coded = ColourMix.KM.canvas(p.width(), p.height(), ColourCanvas.WHITE);
            ColourCanvas reference = new FloatKmCanvas(p.width(), p.height(), ColourCanvas.WHITE);
            try (StrokeCursor c = p.strokes()) {
                while (c.hasNext()) {
                    Stroke s = c.next();
                    coded.paint(s.image(), s.x(), s.y());
                    reference.paint(s.image(), s.x(), s.y());
                }
            }
            System.out.println(compare(folder, p.strokeCount(), reference.image().pixels(), coded.image().pixels()));
            System.out.println("  " + unrounded(p.width(), p.height(), reference, coded));
        }
    }

    /** One line: the painting, its pixels, how many differ, max and mean CIEDE2000 and CIE76, the largest level step. */
    static String compare(String name, int strokes, int[] want, int[] got) {
        double max2000 = 0, sum2000 = 0, max76 = 0, sum76 = 0;
        int differ = 0, maxLevel = 0;
        double[] de = new double[want.length];
        for (int i = 0; i < want.length; i++) {
            int a = want[i] & 0xFFFFFF, b = got[i] & 0xFFFFFF;
            if (a == b) continue;
            differ++;
            for (int sh = 0; sh < 24; sh += 8) maxLevel = Math.max(maxLevel, Math.abs(((a >> sh) & 255) - ((b >> sh) & 255)));
            double d2000 = DeltaE.ciede2000(a, b), d76 = DeltaE.cie76(a, b);
            de[i] = d2000;
            max2000 = Math.max(max2000, d2000);
            sum2000 += d2000;
            max76 = Math.max(max76, d76);
            sum76 += d76;
        }
        Arrays.sort(de);
        int n = want.length;
        return String.format(Locale.ROOT,
                "%s: %d strokes, %d px, %d differ (%.3f %%), largest step %d levels; CIEDE2000 max %.3f mean %.5f 99.99th %.3f; CIE76 max %.3f mean %.5f",
                name, strokes, n, differ, 100.0 * differ / n, maxLevel, max2000, sum2000 / n, de[(int) (n * 0.9999)], max76, sum76 / n);
    }

    /** Max and mean CIEDE2000 between the two canvases' unrounded colours (clamped to the sRGB cube, as images are). */
    static String unrounded(int w, int h, ColourCanvas want, ColourCanvas got) {
        double max = 0, sum = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double[] a = FloatKmCanvas.linear(want, x, y), b = FloatKmCanvas.linear(got, x, y);
                double d = DeltaE.ciede2000(DeltaE.lab(a[0], a[1], a[2]), DeltaE.lab(b[0], b[1], b[2]));
                max = Math.max(max, d);
                sum += d;
            }
        return String.format(Locale.ROOT, "before rounding to 8 bits: CIEDE2000 max %.4f mean %.5f", max, sum / ((double) w * h));
    }
}
