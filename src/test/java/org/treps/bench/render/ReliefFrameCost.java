package org.treps.bench.render;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.treps.compose.relief.HorizonBaker;
import org.treps.model.HeightMap;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;

/**
 * CPU time per OSMesa frame with the relief switched on (1920x1080 of a 4096x4096 canvas, as {@link FrameCost}), and
 * the horizon bake's time at 1024x768 and 4096x4096. Run with LP_NUM_THREADS=0 (see {@link FrameCost}):
 * <pre>LP_NUM_THREADS=0 java -cp target/test-classes:target/classes:DEPS org.treps.bench.render.ReliefFrameCost [frames [frames-only] | bake]</pre>
 * ({@code frames-only} skips the bake timing, a minute of CPU on a 4096² field).
 */
public final class ReliefFrameCost {
    public static void main(String[] args) {
        if (args.length > 0 && args[0].equals("bake")) { bakeTimes(); return; }
        int frames = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        if (args.length < 2 || !args[1].equals("frames-only")) bakeTimes();
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        HeightMap heights = BenchCanvas.heights();
        ReliefMaps relief = ReliefMaps.bake(heights, 8);
        try (OffscreenRenderer r = OffscreenRenderer.open();
             CanvasTextures t = r.upload(BenchCanvas.colour(), BenchCanvas.normals(), relief, n -> {})) {
            System.out.println("# " + r.describe() + ", LP_NUM_THREADS=" + System.getenv("LP_NUM_THREADS"));
            Map<String, Relief> cases = new LinkedHashMap<>();
            cases.put("none", Relief.NONE);
            cases.put("shadows", Relief.NONE.withShadows(true));
            cases.put("occlusion", Relief.NONE.withOcclusion(true));
            cases.put("shadows+AO", Relief.DEFAULT);
            cases.put("parallax", Relief.NONE.withEye(new Relief.Eye(0.2, 0.3, 1.0)));
            cases.put("all", Relief.DEFAULT.withEye(new Relief.Eye(0.2, 0.3, 1.0)));
            System.out.printf("%-14s %-12s %6s %12s %12s %12s%n", "shader", "relief", "lights", "cpu ms/frame", "fps 1 core", "fps 2 cores");
            for (int lights = 1; lights <= 2; lights++) {
                Lighting l = Lighting.defaults().withLights(List.of(Light.white(0.1, 0.3, 0.2), Light.warm(0.8, 0.7, 0.4)).subList(0, lights));
                for (Map.Entry<String, Relief> c : cases.entrySet()) {
                    Shading s = Shading.PHONG;
                    for (int i = 0; i < 3; i++) r.draw(t, s, l, c.getValue(), BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
                    long start = cpu.getCurrentThreadCpuTime();
                    for (int i = 0; i < frames; i++) r.draw(t, s, l, c.getValue(), BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
                    double ms = (cpu.getCurrentThreadCpuTime() - start) / 1e6 / frames;
                    System.out.printf("%-14s %-12s %6d %12.1f %12.1f %12.1f%n", s.cliName(), c.getKey(), lights, ms, 1000 / ms, 2000 / ms);
                }
            }
        }
    }

    /** Best of 5 wall-clock and process CPU seconds of the bake (all threads, GC included), after two warm-ups. */
    private static void bakeTimes() {
        for (int[] size : new int[][] {{1024, 768}, {4096, 4096}}) {
            float[] h = new float[size[0] * size[1]];
            for (int y = 0; y < size[1]; y++)
                for (int x = 0; x < size[0]; x++) h[y * size[0] + x] = (float) (0.5 + 0.5 * Math.sin(x * 0.05 + Math.sin(y * 0.013)) * Math.cos(y * 0.03));
            HeightMap map = new HeightMap(size[0], size[1], h);
            var os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
            double best = Double.MAX_VALUE, bestCpu = Double.MAX_VALUE;
            for (int i = 0; i < 7; i++) {
                long start = System.nanoTime(), cpuStart = os.getProcessCpuTime();
                HorizonBaker.bake(map, 8);
                if (i >= 2) {
                    best = Math.min(best, (System.nanoTime() - start) / 1e9);
                    bestCpu = Math.min(bestCpu, (os.getProcessCpuTime() - cpuStart) / 1e9);
                }
            }
            System.out.printf("bake %dx%d: best %.3f s wall, %.3f s CPU (all threads; ≈ %.3f s wall on 2 idle cores)%n",
                    size[0], size[1], best, bestCpu, bestCpu / 2);
        }
    }
}
