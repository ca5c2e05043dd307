package org.treps.bench.render;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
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
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.relief.ReliefDepth;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.Shading;
import org.treps.render.Varnish;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.PreviewRenderer;

/**
 * The designer's Lit preview of the 1024x768 sample (samples/astronaut-strokes, Standard chain, shadows and occlusion
 * on, Phong, the default light) after a change, as {@code ui.LitPreview} makes it: {@code firstPicture} the time to
 * the reduced picture, {@code fullPicture} the time to the full shadowed one (the reduced one first, as the preview
 * does), for a change of the lighting (a varnish slider: the horizons are kept) and of the maps (a build: shrink and
 * bake again); {@code cancelLatency} the time from a cancel in the middle of a full render to the render's end, and
 * the most rows any render finished after its cancel. Run from the project folder:
 * {@code mvn -o -Pbench test-compile exec:exec -Dbench.args="LitPreviewBenchmark -f 1 -wi 2 -i 3"}
 * (docs/performance.md, "The designer's Lit preview"); add {@code -p canvas=4096} for a 4096x4096 canvas.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = "-Xmx3g")   // 4096²: the maps, their horizons and two pictures
@Warmup(iterations = 2, time = 3)
@Measurement(iterations = 3, time = 5)
public class LitPreviewBenchmark {

    /** The maps, made once: the sample built with the Standard chain, or ({@code -p canvas=4096}) BenchCanvas's 4096² paint. */
    @State(Scope.Benchmark)
    public static class Sample {
        @Param({"sample"}) public String canvas;
        RgbaImage colour;
        NormalMap normals;
        HeightMap heights;
        double depth;

        @Setup public void build() throws IOException {
            if (canvas.equals("4096")) {
                colour = BenchCanvas.colour();
                normals = BenchCanvas.normals();
                heights = BenchCanvas.heights();
                depth = ReliefDepth.DEFAULT_PX;
                return;
            }
            Painting p = PaintingFiles.open(Path.of("samples", "astronaut-strokes"));
            FilterChain chain = ChainPresets.load("standard");
            Surface surface = SurfaceBuilder.build(p, chain, BuildOptions.defaults());
            colour = p.colour();
            normals = surface.normalMap();
            heights = surface.heightMap();
            depth = ReliefDepth.of(chain);
        }

        PreviewRenderer.Request request(Lighting l) {
            return new PreviewRenderer.Request(colour, normals, heights, depth, Relief.DEFAULT, Shading.PHONG, l);
        }
    }

    /** What changed: the lighting (the renderer keeps its horizons) or the maps (a fresh renderer bakes them again). */
    @State(Scope.Thread)
    public static class Change {
        @Param({"lighting", "maps"}) public String change;
        PreviewRenderer renderer = new PreviewRenderer();
        int step;

        /** The next change's request; a varnish gloss that differs from the last one's. */
        PreviewRenderer.Request next(Sample s) {
            if (change.equals("maps")) renderer = new PreviewRenderer();
            step++;
            return s.request(Lighting.defaults().withVarnish(Varnish.NONE.withGloss(step % 2 == 0 ? 0 : 0.3)));
        }
    }

    @Benchmark public RgbaImage firstPicture(Sample s, Change c) {
        return c.renderer.first(c.next(s), new CancelToken());
    }

    @Benchmark public RgbaImage fullPicture(Sample s, Change c) {
        PreviewRenderer.Request r = c.next(s);
        c.renderer.first(r, new CancelToken());
        return c.renderer.full(r, new CancelToken());
    }

    /** A full render (horizons kept) started on a thread of its own and 100 rows in, for each invocation to cancel. */
    @State(Scope.Thread)
    public static class Running {
        static final int ROWS_BEFORE_CANCEL = 100;
        final ExecutorService thread = Executors.newSingleThreadExecutor();
        final PreviewRenderer renderer = new PreviewRenderer();
        final AtomicInteger mostAfterCancel = new AtomicInteger();
        CancelToken token;
        Future<RgbaImage> render;

        @Setup(Level.Invocation) public void start(Sample s) throws InterruptedException {
            CountDownLatch rowsIn = new CountDownLatch(ROWS_BEFORE_CANCEL);
            token = new CancelToken(y -> rowsIn.countDown());
            PreviewRenderer.Request r = s.request(Lighting.defaults());
            render = thread.submit(() -> renderer.full(r, token));
            rowsIn.await();
        }

        @TearDown(Level.Invocation) public void count() { mostAfterCancel.accumulateAndGet(token.rowsAfterCancel(), Math::max); }

        @TearDown(Level.Trial) public void report() {
            thread.shutdown();
            System.out.println("# most rows finished after a cancel: " + mostAfterCancel.get() + " (common pool parallelism "
                    + java.util.concurrent.ForkJoinPool.getCommonPoolParallelism() + ", plus the calling thread)");
        }
    }

    @Benchmark public int cancelLatency(Running r) throws InterruptedException {
        r.token.cancel();
        try {
            r.render.get();
            throw new IllegalStateException("the render ended before its cancel; cancel earlier than row " + Running.ROWS_BEFORE_CANCEL);
        } catch (ExecutionException e) {
            if (!(e.getCause() instanceof java.util.concurrent.CancellationException)) throw new IllegalStateException(e.getCause());
        }
        return r.token.rowsDone();
    }
}
