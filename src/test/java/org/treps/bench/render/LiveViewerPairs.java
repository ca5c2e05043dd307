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
 * {@code xvfb-run -a java -cp target/classes:target/test-classes:$(deps) org.treps.bench.render.LiveViewerPairs [PAIRS] [full]}.
 * Besides wall time it prints the process's CPU time per build (all threads), which a loaded machine disturbs less.
 */
public final class LiveViewerPairs {
    private LiveViewerPairs() {}

    /** The second argument "full": frames go in at full resolution (setMaps), as before showGrowing, to compare. */
    private static boolean fullResolution;

    public static void main(String[] args) {
        int pairs = args.length > 0 ? Integer.parseInt(args[0]) : 8;
        fullResolution = args.length > 1 && args[1].equals("full");
        Painting painting = PaintingFiles.open(Path.of("samples/astronaut-strokes"));
        FilterChain chain = ChainPresets.load("standard");
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(painting.width(), painting.height()), painting.colour(),
                NormalMap.flat(painting.width(), painting.height()), Lighting.defaults())) {
            for (int i = 0; i < 2; i++) { off(painting, chain); withViewer(painting, chain, viewer, new int[1]); }
            double[] ratios = new double[pairs], cpuRatios = new double[pairs];
            for (int i = 0; i < pairs; i++) {
                int[] frames = new int[1];
                double a, b, ca, cb;
                if (i % 2 == 0) {
                    long c0 = cpuNanos(); a = off(painting, chain); long c1 = cpuNanos(); b = withViewer(painting, chain, viewer, frames);
                    ca = (c1 - c0) / 1e6; cb = (cpuNanos() - c1) / 1e6;
                } else {
                    long c0 = cpuNanos(); b = withViewer(painting, chain, viewer, frames); long c1 = cpuNanos(); a = off(painting, chain);
                    cb = (c1 - c0) / 1e6; ca = (cpuNanos() - c1) / 1e6;
                }
                ratios[i] = b / a;
                cpuRatios[i] = cb / ca;
                System.out.printf(Locale.ROOT, "pair %2d: off %6.0f ms (CPU %5.0f), viewer %6.0f ms (CPU %5.0f, %d frames), viewer/off %.3f, CPU %.3f%n",
                        i, a, ca, b, cb, frames[0], b / a, cb / ca);
            }
            Arrays.sort(ratios);
            Arrays.sort(cpuRatios);
            System.out.printf(Locale.ROOT, "median viewer/off %.3f (min %.3f, max %.3f); process CPU viewer/off %.3f (min %.3f, max %.3f)%n",
                    ratios[pairs / 2], ratios[0], ratios[pairs - 1], cpuRatios[pairs / 2], cpuRatios[0], cpuRatios[pairs - 1]);
        }
    }

    /** This process's CPU time, all threads (Java 3D's included): a cost that a loaded machine's waiting leaves out. */
    private static long cpuNanos() {
        return ((com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }

    private static double off(Painting p, FilterChain chain) {
        long t0 = System.nanoTime();
        SurfaceBuilder.build(p, chain, BuildOptions.defaults());
        return (System.nanoTime() - t0) / 1e6;
    }

    private static double withViewer(Painting p, FilterChain chain, CanvasViewer viewer, int[] frames) {
        long t0 = System.nanoTime();
        try (LiveNormals live = new LiveNormals(chain, f -> {
            if (fullResolution) viewer.setMaps(p.colour(), f.normals());
            else viewer.showGrowing(p.colour(), f.normals());
        })) {
            SurfaceBuilder.build(p, chain, BuildOptions.defaults().withLiveView(live, 300));
            live.close();   // the frames taken are shown before the build hands back its maps, as in the GUI
            frames[0] = live.frames();
        }
        // the finished maps then go to an open viewer whether or not it grew on the way: not the live view's cost
        return (System.nanoTime() - t0) / 1e6;
    }
}
