package org.treps.bench.compose;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.compose.colour.FloatKmCanvas;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * The colour canvases alone, in CPU time of the calling thread (which the shared machine's load barely touches): the
 * strokes of a painting (pixels read beforehand) laid on a fresh canvas, a first pass that fits every paint's
 * spectrum, a second pass over the same canvas that only mixes, then the conversion to the image. {@code km} is the
 * product's 16-bit canvas, {@code km17} the 17-float one it replaced ({@link FloatKmCanvas}), {@code alpha} the sRGB
 * over. The kinds alternate round by round; prints the best and the median of each step (docs/performance.md,
 * "Colour compositing"). Run from the project folder:
 * {@code java -cp target/classes:target/test-classes:$(cat cp.txt) org.treps.bench.compose.KmCanvasCpuTime [ROUNDS] [PAINTING]}.
 */
public final class KmCanvasCpuTime {
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private KmCanvasCpuTime() {}

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 8;
        Painting p = PaintingFiles.open(Path.of(args.length > 1 ? args[1] : "samples/astronaut-strokes"));
        List<Stroke> strokes = new ArrayList<>();
        List<RgbaImage> images = new ArrayList<>();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                strokes.add(s);
                images.add(s.image());
            }
        }
        String[] kinds = {"alpha", "km", "km17"};
        double[][][] ms = new double[kinds.length][3][rounds];
        for (int r = -2; r < rounds; r++) {
            // two rounds to warm up the compiler, not counted
            for (int k = 0; k < kinds.length; k++) {
                int kind = (r & 1) == 0 ? k : kinds.length - 1 - k;
                String name = kinds[kind];
                Supplier<ColourCanvas> make = () -> name.equals("km17") ? new FloatKmCanvas(p.width(), p.height(), ColourCanvas.WHITE)
                        : ColourMix.parse(name).canvas(p.width(), p.height(), ColourCanvas.WHITE);
                long t0 = cpu();
                ColourCanvas canvas = make.get();
                paint(canvas, strokes, images);
                long t1 = cpu();
                paint(canvas, strokes, images);
                long t2 = cpu();
                canvas.image();
                long t3 = cpu();
                if (r < 0) continue;
                ms[kind][0][r] = (t1 - t0) / 1e6;
                ms[kind][1][r] = (t2 - t1) / 1e6;
                ms[kind][2][r] = (t3 - t2) / 1e6;
            }
        }
        System.out.printf(Locale.ROOT, "%s: %dx%d, %d strokes, %d rounds; CPU ms of one thread, best / median%n",
                p.name(), p.width(), p.height(), strokes.size(), rounds);
        for (int k = 0; k < kinds.length; k++)
            System.out.printf(Locale.ROOT, "%-6s new canvas + first pass (fits) %s | second pass (mixing only) %s | to the image %s%n",
                    kinds[k], stat(ms[k][0]), stat(ms[k][1]), stat(ms[k][2]));
    }

    private static void paint(ColourCanvas canvas, List<Stroke> strokes, List<RgbaImage> images) {
        for (int i = 0; i < strokes.size(); i++) canvas.paint(images.get(i), strokes.get(i).x(), strokes.get(i).y());
    }

    private static long cpu() { return THREADS.getCurrentThreadCpuTime(); }

    private static String stat(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return String.format(Locale.ROOT, "%7.1f / %7.1f", s[0], s[s.length / 2]);
    }
}
