package org.treps.bench.render;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import org.treps.compose.BuildOptions;
import org.treps.compose.LiveNormals;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/**
 * What an open viewer costs a GUI build (issue 14: the live view may slow it by at most 20 %): builds of the sample
 * with no live view and with LiveNormals frames handed to a Java 3D viewer's {@code showGrowing}, as the GUI does for a
 * viewer opened from the tab, in interleaved pairs (off, viewer, viewer, off, ...). The viewer is off-screen, so its
 * own drawing (which an on-screen viewer does whether or not a build runs) is left out. Needs an X display. Run:
 * {@code xvfb-run -a java -cp target/classes:target/test-classes:$(deps) org.treps.bench.render.LiveViewerPairs [PAIRS]}.
 */
public final class LiveViewerPairs {
    private LiveViewerPairs() {}

    public static void main(String[] args) {
        int pairs = args.length > 0 ? Integer.parseInt(args[0]) : 8;
        Painting painting = PaintingFiles.open(Path.of("samples/astronaut-strokes"));
        FilterChain chain = ChainPresets.load("standard");
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(painting.width(), painting.height()), painting.colour(),
                NormalMap.flat(painting.width(), painting.height()), Lighting.defaults())) {
            for (int i = 0; i < 2; i++) { off(painting, chain); withViewer(painting, chain, viewer, new int[1]); }
            double[] ratios = new double[pairs];
            for (int i = 0; i < pairs; i++) {
                int[] frames = new int[1];
                double a, b;
                if (i % 2 == 0) { a = off(painting, chain); b = withViewer(painting, chain, viewer, frames); }
                else { b = withViewer(painting, chain, viewer, frames); a = off(painting, chain); }
                ratios[i] = b / a;
                System.out.printf(Locale.ROOT, "pair %2d: off %6.0f ms, viewer %6.0f ms (%d frames), viewer/off %.3f%n", i, a, b, frames[0], b / a);
            }
            Arrays.sort(ratios);
            System.out.printf(Locale.ROOT, "median viewer/off %.3f (min %.3f, max %.3f)%n", ratios[pairs / 2], ratios[0], ratios[pairs - 1]);
        }
    }

    private static double off(Painting p, FilterChain chain) {
        long t0 = System.nanoTime();
        SurfaceBuilder.build(p, chain, BuildOptions.defaults());
        return (System.nanoTime() - t0) / 1e6;
    }

    private static double withViewer(Painting p, FilterChain chain, CanvasViewer viewer, int[] frames) {
        long t0 = System.nanoTime();
        try (LiveNormals live = new LiveNormals(chain, f -> viewer.showGrowing(p.colour(), f.normals()))) {
            SurfaceBuilder.build(p, chain, BuildOptions.defaults().withLiveView(live, 300));
            live.close();   // the frames taken are shown before the build hands back its maps, as in the GUI
            frames[0] = live.frames();
        }
        // the finished maps then go to an open viewer whether or not it grew on the way: not the live view's cost
        return (System.nanoTime() - t0) / 1e6;
    }
}
