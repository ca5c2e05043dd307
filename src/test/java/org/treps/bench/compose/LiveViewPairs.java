package org.treps.bench.compose;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.treps.compose.BuildOptions;
import org.treps.compose.LiveNormals;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.render.reference.LivePreview;

/**
 * {@link LiveViewBenchmark}'s two cases run as interleaved pairs (off, lit, lit, off, ...) in one JVM, so a
 * machine whose load drifts (the shared development machine) hits both alike; prints each pair, the
 * median ratio lit/off and the frames each lit build showed. Run:
 * {@code java -cp target/classes:target/test-classes:$(deps) org.treps.bench.compose.LiveViewPairs [PAIRS] [PAINTING]}.
 */
public final class LiveViewPairs {
    private LiveViewPairs() {}

    /** The mean frame time of the last lit build. */
    private static final double[] frameMs = new double[1];

    public static void main(String[] args) {
        int pairs = args.length > 0 ? Integer.parseInt(args[0]) : 12;
        Painting painting = PaintingFiles.open(Path.of(args.length > 1 ? args[1] : "samples/astronaut-strokes"));
        FilterChain chain = ChainPresets.load("standard");
        painting.colour();
        for (int i = 0; i < 2; i++) { off(painting, chain); lit(painting, chain, new int[1]); }
        List<Double> ratios = new ArrayList<>();
        double sumOff = 0, sumLit = 0;
        for (int i = 0; i < pairs; i++) {
            int[] frames = new int[1];
            double a, b;
            if (i % 2 == 0) { a = off(painting, chain); b = lit(painting, chain, frames); }
            else { b = lit(painting, chain, frames); a = off(painting, chain); }
            sumOff += a;
            sumLit += b;
            ratios.add(b / a);
            System.out.printf(Locale.ROOT, "pair %2d: off %6.0f ms, lit %6.0f ms (%d frames of %.0f ms), lit/off %.3f%n", i, a, b, frames[0], frameMs[0], b / a);
        }
        double[] r = ratios.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        System.out.printf(Locale.ROOT, "mean off %.0f ms, mean lit %.0f ms, median lit/off %.3f (min %.3f, max %.3f)%n",
                sumOff / pairs, sumLit / pairs, r[r.length / 2], r[0], r[r.length - 1]);
        System.out.println(Arrays.toString(r));
    }

    private static double off(Painting p, FilterChain chain) {
        long t0 = System.nanoTime();
        SurfaceBuilder.build(p, chain, BuildOptions.defaults());
        return (System.nanoTime() - t0) / 1e6;
    }

    private static double lit(Painting p, FilterChain chain, int[] frames) {
        long t0 = System.nanoTime();
        LivePreview preview = new LivePreview(p.colour(), 320);
        try (LiveNormals lit = new LiveNormals(chain, f -> preview.light(f.normals()))) {
            SurfaceBuilder.build(p, chain, BuildOptions.defaults().withLiveView(lit, 300));
            lit.close();   // the frames taken are lit before the build hands back its maps, as in the GUI
            frames[0] = lit.frames(); frameMs[0] = lit.meanFrameMillis();
        }
        return (System.nanoTime() - t0) / 1e6;
    }
}
