package org.treps.bench.render;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.List;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;

/**
 * CPU time per OSMesa frame (1920x1080 of a 4096x4096 canvas), which a shared, loaded machine cannot distort the
 * way it distorts wall-clock frame rates. Run with LP_NUM_THREADS=0 so llvmpipe rasterises on the calling thread
 * and the thread's CPU time is the whole cost; frames/s on k idle cores is then about k / (CPU seconds a frame).
 * <pre>LP_NUM_THREADS=0 java -cp target/test-classes:target/classes:DEPS org.treps.bench.render.FrameCost [frames]</pre>
 */
public final class FrameCost {
    public static void main(String[] args) {
        int frames = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        try (OffscreenRenderer r = OffscreenRenderer.open();
             CanvasTextures t = r.upload(BenchCanvas.colour(), BenchCanvas.normals(), n -> {})) {
            System.out.println("# " + r.describe() + ", LP_NUM_THREADS=" + System.getenv("LP_NUM_THREADS"));
            System.out.printf("%-14s %6s %12s %12s %12s%n", "shader", "lights", "cpu ms/frame", "fps 1 core", "fps 2 cores");
            for (int lights = 1; lights <= 2; lights++) {
                Lighting l = Lighting.defaults().withLights(List.of(Light.white(0.3, 0.3, 0.6), Light.warm(0.8, 0.7, 0.4)).subList(0, lights));
                for (Shading s : Shading.values()) {
                    if (lights == 2 && (s == Shading.FLAT || s == Shading.GOURAUD)) continue;   // they use one light at most
                    for (int i = 0; i < 3; i++) r.draw(t, s, l, BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
                    long start = cpu.getCurrentThreadCpuTime();
                    for (int i = 0; i < frames; i++) r.draw(t, s, l, BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
                    double ms = (cpu.getCurrentThreadCpuTime() - start) / 1e6 / frames;
                    System.out.printf("%-14s %6d %12.1f %12.1f %12.1f%n", s.cliName(), lights, ms, 1000 / ms, 2000 / ms);
                }
            }
        }
    }
}
