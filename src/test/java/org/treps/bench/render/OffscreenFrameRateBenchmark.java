package org.treps.bench.render;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;

/**
 * Frames per second of each shading model through OSMesa: a 1920x1080 frame of a 4096x4096 canvas, drawn and
 * finished (glFinish), without read-back; {@code drawAndRead} adds glReadPixels for Phong, what `treps render` pays.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx4g")
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 3)
public class OffscreenFrameRateBenchmark {
    @Param({"flat", "gouraud", "phong", "blinn-phong", "cook-torrance"})
    String shader;

    /** 1 or 2 lights (white; warm second). */
    @Param({"2"})
    int lights;

    private OffscreenRenderer renderer;
    private CanvasTextures textures;
    private Shading shading;
    private Lighting lighting;

    @Setup(Level.Trial) public void open() {
        shading = Shading.parse(shader);
        lighting = Lighting.defaults().withLights(List.of(Light.white(0.3, 0.3, 0.6), Light.warm(0.8, 0.7, 0.4)).subList(0, lights));
        renderer = OffscreenRenderer.open();
        textures = renderer.upload(BenchCanvas.colour(), BenchCanvas.normals(), n -> {});
    }

    @TearDown(Level.Trial) public void close() {
        textures.close();
        renderer.close();
    }

    @Benchmark public void draw() {
        renderer.draw(textures, shading, lighting, BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
    }

    @Benchmark public Object drawAndRead() {
        if (shading != Shading.PHONG) return null;   // one read-back figure is enough
        renderer.draw(textures, shading, lighting, BenchCanvas.FRAME_W, BenchCanvas.FRAME_H);
        return renderer.read();
    }
}
