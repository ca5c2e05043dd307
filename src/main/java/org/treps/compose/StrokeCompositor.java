package org.treps.compose;

import java.util.ArrayDeque;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.LongAdder;
import org.treps.compose.colour.ColourCanvas;
import org.treps.filters.StrokeField;
import org.treps.filters.StrokeFilter;
import org.treps.filters.StrokeInfo;
import org.treps.model.HeightMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Streams a painting's strokes, runs the stroke filters on worker threads and blends the stamps onto
 * the canvas on the calling thread, strictly in paint order. At most {@code 4 * threads} stamps are in
 * flight, so memory does not grow with the stroke count. Each stamp is a pure function of its stroke and
 * the blend order is fixed, so any thread count gives bit-identical heights.
 */
final class StrokeCompositor {
    private static final int IN_FLIGHT_PER_THREAD = 4;
    private static final int PROGRESS_EVERY = 64;

    /**
     * A stroke's height stamp and its blend weight (coverage times stroke alpha), placed on the canvas;
     * its pixels too when colours are composited (else null).
     */
    private record Stamp(int x, int y, int width, int height, float[] heights, float[] weights, RgbaImage image) {}

    private final List<StrokeFilter> filters;
    private final float strokeAlpha;
    private final BuildOptions options;
    private final LongAdder[] filterNanos;
    /** Null when the build composites no colour. */
    private ColourCanvas colour;
    private long readNanos;
    private long blendNanos;
    private long colourNanos;

    StrokeCompositor(List<StrokeFilter> filters, double strokeAlpha, BuildOptions options) {
        this.filters = filters;
        this.strokeAlpha = (float) strokeAlpha;
        this.options = options;
        this.filterNanos = new LongAdder[filters.size()];
        for (int i = 0; i < filterNanos.length; i++) filterNanos[i] = new LongAdder();
    }

    /** Composes every stroke of {@code painting} onto a zero (black) canvas. */
    HeightMap compose(Painting painting) {
        int w = painting.width(), h = painting.height();
        float[] canvas = new float[w * h];
        if (options.colour() != null) colour = options.colour().mix().canvas(w, h, options.colour().groundRgb());
        int total = Math.max(1, painting.strokeCount());
        int threads = options.threads();
        ExecutorService pool = threads > 1 ? Executors.newFixedThreadPool(threads, workerThreads()) : null;
        ArrayDeque<Future<Stamp>> inFlight = new ArrayDeque<>();
        long done = 0;
        try (StrokeCursor cursor = painting.strokes()) {
            int index = 0;
            while (true) {
                if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(done);
                long t0 = System.nanoTime();
                if (!cursor.hasNext()) break;
                Stroke stroke = cursor.next();
                // the image is read here, on one thread: a stroke source need not be thread-safe
                RgbaImage image = stroke.image();
                readNanos += System.nanoTime() - t0;
                StrokeInfo info = new StrokeInfo(stroke.id(), Math.min(index, total - 1), total);
                index++;
                if (pool == null) {
                    blend(canvas, w, h, stamp(stroke, image, info));
                    done = report(++done, total, canvas, w, h);
                    continue;
                }
                inFlight.add(pool.submit(() -> stamp(stroke, image, info)));
                if (inFlight.size() >= threads * IN_FLIGHT_PER_THREAD) {
                    blend(canvas, w, h, await(inFlight.poll()));
                    done = report(++done, total, canvas, w, h);
                }
            }
            while (!inFlight.isEmpty()) {
                if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(done);
                blend(canvas, w, h, await(inFlight.poll()));
                done = report(++done, total, canvas, w, h);
            }
        } finally {
            if (pool != null) pool.shutdownNow();
        }
        options.progress().update(done, done);
        return new HeightMap(w, h, canvas);
    }

    private long report(long done, long total, float[] canvas, int w, int h) {
        if (done % PROGRESS_EVERY == 0) options.progress().update(done, total);
        int every = options.liveViewEvery();
        if (every > 0 && done % every == 0 && options.liveView().wants(done, total))
            options.liveView().update(new HeightMap(w, h, canvas.clone()), done, total);
        return done;
    }

    private Stamp stamp(Stroke stroke, RgbaImage image, StrokeInfo info) {
        StrokeField field = StrokeField.of(image, info);
        for (int i = 0; i < filters.size(); i++) {
            long t0 = System.nanoTime();
            field = filters.get(i).apply(field);
            filterNanos[i].add(System.nanoTime() - t0);
        }
        float[] value = field.value(), coverage = field.coverage();
        float[] heights = new float[value.length], weights = new float[value.length];
        for (int i = 0; i < value.length; i++) {
            float v = value[i];
            heights[i] = v < 0 ? 0 : (v > 1 ? 1 : v);
            weights[i] = coverage[i] * strokeAlpha;
        }
        return new Stamp(stroke.x(), stroke.y(), stroke.width(), stroke.height(), heights, weights, colour != null ? image : null);
    }

    /** Alpha-blends one stamp over the canvas, clipped at the canvas edges. */
    private void blend(float[] canvas, int cw, int ch, Stamp s) {
        long t0 = System.nanoTime();
        int x0 = Math.max(0, -s.x), x1 = Math.min(s.width, cw - s.x);
        int y0 = Math.max(0, -s.y), y1 = Math.min(s.height, ch - s.y);
        for (int row = y0; row < y1; row++) {
            int src = row * s.width, dst = (s.y + row) * cw + s.x;
            for (int col = x0; col < x1; col++) {
                float a = s.weights[src + col];
                if (a == 0) continue;
                int d = dst + col;
                canvas[d] = canvas[d] * (1 - a) + s.heights[src + col] * a;
            }
        }
        long t1 = System.nanoTime();
        blendNanos += t1 - t0;
        if (colour != null) {
            // the stroke's own alpha, not the chain's stroke alpha (a height setting)
            colour.paint(s.image, s.x, s.y);
            colourNanos += System.nanoTime() - t1;
        }
    }

    private static Stamp await(Future<Stamp> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new BuildCancelledException(0);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException r) throw r;
            if (c instanceof Error err) throw err;
            throw new IllegalStateException(c);
        }
    }

    private static ThreadFactory workerThreads() {
        AtomicInteger n = new AtomicInteger();
        return r -> {
            Thread t = new Thread(r, "treps-stroke-filter-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }

    long filterNanos(int i) { return filterNanos[i].sum(); }
    long readNanos() { return readNanos; }
    long blendNanos() { return blendNanos; }
    long colourNanos() { return colourNanos; }
    /** The composited colour image; null when the build asked for none. */
    RgbaImage colourImage() { return colour == null ? null : colour.image(); }
}
