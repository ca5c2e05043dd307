package org.treps.bench.render;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.Locale;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/**
 * Where one live frame into an open viewer goes (issue 14), in CPU time, which a loaded machine disturbs less than
 * wall time: the normals of a partial canvas of the sample (Standard chain), then {@code showGrowing} (the reduced
 * refill a live frame uses) or {@code setMaps} (a full-resolution refill, what every frame cost before), on an
 * off-screen Phong viewer; also the whole process's CPU a frame, Java 3D's threads included. Needs an X display. Run:
 * {@code xvfb-run -a java -cp target/classes:target/test-classes:$(deps) org.treps.bench.render.LiveViewerFrameCost [FRAMES]}.
 */
public final class LiveViewerFrameCost {
    private LiveViewerFrameCost() {}

    public static void main(String[] args) {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 20;
        Painting p = PaintingFiles.open(Path.of("samples/astronaut-strokes"));
        FilterChain chain = ChainPresets.load("standard");
        HeightMap[] half = new HeightMap[1];
        SurfaceBuilder.build(p, chain, BuildOptions.defaults().withLiveView((h, done, total) -> {
            if (half[0] == null && 2 * done >= total) half[0] = h;
        }, 300));
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        try (CanvasViewer v = Viewers.create(Shading.PHONG, Canvases.offScreen(p.width(), p.height()), p.colour(),
                NormalMap.flat(p.width(), p.height()), Lighting.defaults())) {
            for (String how : new String[] {"warm-up", "showGrowing", "setMaps", "showGrowing", "setMaps"}) {
                long process0 = processCpu(), normals = 0, show = 0;
                for (int i = 0; i < n; i++) {
                    long t0 = threads.getCurrentThreadCpuTime();
                    NormalMap normalMap = SurfaceBuilder.normalsOf(half[0], chain);
                    long t1 = threads.getCurrentThreadCpuTime();
                    if (how.equals("setMaps")) v.setMaps(p.colour(), normalMap);
                    else v.showGrowing(p.colour(), normalMap);
                    show += threads.getCurrentThreadCpuTime() - t1;
                    normals += t1 - t0;
                }
                System.out.printf(Locale.ROOT, "%-11s a frame: normals %.1f ms CPU, %s %.1f ms CPU; the whole process %.1f ms CPU%n",
                        how, normals / 1e6 / n, how, show / 1e6 / n, (processCpu() - process0) / 1e6 / n);
            }
        }
    }

    private static long processCpu() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }
}
