package org.treps.render.reference;

import java.util.stream.IntStream;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.TextureFit;

/**
 * The designer's Lit preview in two pictures per change (docs/user-guide.md): {@link #first} lights the maps shrunk
 * to at most {@link #FIRST_SIDE} pixels on the longer side, shadows included, and scales the result back up, so
 * something lit shows within a fraction of a second; {@link #full} then lights them at full size. Both go through
 * {@link HorizonRenderer}. The horizons (and the shrunk maps) depend on the maps only, not on the lighting, so they
 * are baked once per height map and depth and kept: a slider dragged costs shading alone. Thread-safe: a cancelled
 * render may still be winding down on one thread while the next starts on another.
 */
public final class PreviewRenderer {
    /** The longer side of the first picture's maps. */
    public static final int FIRST_SIDE = 512;

    /**
     * One change's request: the maps (not modified; {@code heights} null for no relief, else {@code colour}'s size, a
     * height of 1 standing {@code depthPx} pixels) and how to light them.
     */
    public record Request(RgbaImage colour, NormalMap normals, HeightMap heights, double depthPx, Relief relief,
                          Shading shading, Lighting lighting) {
        public Request {
            if (!normals.sameSize(colour.width(), colour.height()) || heights != null && !heights.sameSize(colour.width(), colour.height()))
                throw new IllegalArgumentException("colour " + colour.width() + "x" + colour.height() + ", normals " + normals + " and heights " + heights + " differ in size");
        }

        boolean relieved() { return heights != null && relief.usesHeight(); }

        int factor() { return TextureFit.factor(colour.width(), colour.height(), FIRST_SIDE); }
    }

    /** The maps of a first picture: shrunk by {@code factor}, keyed by the full maps they came from. */
    private record Shrunk(RgbaImage from, NormalMap normalsFrom, HeightMap heightsFrom, double depthFrom, int factor,
                          RgbaImage colour, NormalMap normals, ReliefMaps relief) {}

    private final Object smallLock = new Object(), fullLock = new Object();
    private Shrunk small;
    private HeightMap bakedFor;
    private double bakedDepth;
    private ReliefMaps baked;

    /**
     * Both pictures of a small made-up surface (640x96, seeded heights), once, on the caller's thread, so that the
     * first real preview of a session runs more compiled code: the sample's first picture after a build took
     * 0.29–0.52 s without it and 0.16–0.34 s with it on the loaded 2-core box, against ~0.05–0.1 s for later changes
     * (LitPreviewLatency, docs/performance.md). About half a second of CPU there.
     */
    public static void warmUp() {
        int w = 640, h = 96;
        java.util.SplittableRandom random = new java.util.SplittableRandom(26);
        float[] heights = new float[w * h], normals = new float[3 * w * h];
        for (int i = 0; i < heights.length; i++) heights[i] = (float) random.nextDouble();
        for (int i = 2; i < normals.length; i += 3) normals[i] = 1;
        Request r = new Request(new RgbaImage(w, h), new NormalMap(w, h, normals), new HeightMap(w, h, heights), 8, Relief.DEFAULT,
                Shading.PHONG, Lighting.defaults());
        PreviewRenderer renderer = new PreviewRenderer();
        renderer.first(r, new CancelToken());
        renderer.full(r, new CancelToken());
    }

    /** Whether {@code r} gets a first picture: its maps are longer than {@link #FIRST_SIDE}, so the full one takes a while. */
    public static boolean hasFirst(Request r) { return r.factor() > 1; }

    /**
     * The first picture: {@code r} lit at reduced size (the depth shrinks with the pixels, so shadows keep their
     * length in canvas widths), scaled up bilinearly to the colour's size.
     *
     * @throws RenderCancelledException when {@code token} is cancelled first
     */
    public RgbaImage first(Request r, CancelToken token) {
        Shrunk s = shrunk(r);
        RgbaImage lit = HorizonRenderer.render(s.colour(), s.normals(), s.relief(), r.relief(), r.shading(), r.lighting(), token);
        return upscale(lit, r.colour().width(), r.colour().height(), token);
    }

    /**
     * The full picture of {@code r}; the first time a height map and depth are met their horizons are baked
     * (about a quarter of a second of CPU for 1024x768, not cancellable), later calls reuse them.
     *
     * @throws RenderCancelledException when {@code token} is cancelled first
     */
    public RgbaImage full(Request r, CancelToken token) {
        ReliefMaps relief = r.relieved() ? bake(r.heights(), r.depthPx()) : null;
        if (token.cancelled()) throw new RenderCancelledException(0, token.rowsDone());
        return HorizonRenderer.render(r.colour(), r.normals(), relief, r.relief(), r.shading(), r.lighting(), token);
    }

    private ReliefMaps bake(HeightMap heights, double depthPx) {
        synchronized (fullLock) {
            if (bakedFor != heights || bakedDepth != depthPx) {
                baked = ReliefMaps.bake(heights, depthPx);
                bakedFor = heights;
                bakedDepth = depthPx;
            }
            return baked;
        }
    }

    private Shrunk shrunk(Request r) {
        // its own lock: a new change's first picture must not wait behind an old change's full-size bake
        synchronized (smallLock) {
            Shrunk s = small;
            int f = r.factor();
            if (s == null || s.from() != r.colour() || s.normalsFrom() != r.normals() || s.heightsFrom() != r.heights()
                    || s.depthFrom() != r.depthPx() || s.factor() != f) {
                // the colour and the normals shrink on the pool while this thread shrinks the heights and bakes them:
                // after a build all of it stands between the change and its first picture
                java.util.concurrent.CompletableFuture<RgbaImage> colour = java.util.concurrent.CompletableFuture.supplyAsync(() -> TextureFit.shrink(r.colour(), f));
                java.util.concurrent.CompletableFuture<NormalMap> normals = java.util.concurrent.CompletableFuture.supplyAsync(() -> TextureFit.shrink(r.normals(), f));
                ReliefMaps relief = r.heights() == null ? null : ReliefMaps.bake(TextureFit.shrink(r.heights(), f), r.depthPx() / f);
                small = s = new Shrunk(r.colour(), r.normals(), r.heights(), r.depthPx(), f, colour.join(), normals.join(), relief);
            }
            return s;
        }
    }

    /**
     * {@code small} scaled to {@code w x h} by bilinear interpolation between pixel centres, edges clamped; opaque
     * pictures only (the renderer's are), so alpha is not weighted.
     */
    static RgbaImage upscale(RgbaImage small, int w, int h, CancelToken token) {
        int sw = small.width(), sh = small.height();
        int[] in = small.pixels(), out = new int[w * h];
        double sx = (double) sw / w, sy = (double) sh / h;
        IntStream.range(0, h).parallel().forEach(y -> {
            token.beforeRow(y);
            double fy = Math.max(0, Math.min(sh - 1, (y + 0.5) * sy - 0.5));
            int y0 = (int) fy, y1 = Math.min(sh - 1, y0 + 1);
            double ay = fy - y0;
            for (int x = 0; x < w; x++) {
                double fx = Math.max(0, Math.min(sw - 1, (x + 0.5) * sx - 0.5));
                int x0 = (int) fx, x1 = Math.min(sw - 1, x0 + 1);
                double ax = fx - x0;
                int a = in[y0 * sw + x0], b = in[y0 * sw + x1], c = in[y1 * sw + x0], d = in[y1 * sw + x1];
                int rgb = 0xff000000;
                for (int shift = 16; shift >= 0; shift -= 8) {
                    double top = (a >> shift & 0xff) + ((b >> shift & 0xff) - (a >> shift & 0xff)) * ax;
                    double bottom = (c >> shift & 0xff) + ((d >> shift & 0xff) - (c >> shift & 0xff)) * ax;
                    rgb |= (int) Math.round(top + (bottom - top) * ay) << shift;
                }
                out[y * w + x] = rgb;
            }
            token.rowDone(y);
        });
        return new RgbaImage(w, h, out);
    }
}
