package org.treps.robustness;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.model.YAxis;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;

/**
 * The stress tests' work, run in this JVM (short variants) or a child JVM with a capped heap. Prints "key value"
 * lines: times in ms, peak heap in bytes, notices.
 * <ul>
 * <li>{@code strokes FOLDER OUT_DIR}: reads a stroke painting from disk, builds it with the standard chain, exports both maps;</li>
 * <li>{@code texture SIDE OUT_DIR RENDER_SIDE}: builds a SIDE x SIDE synthetic painting, exports, renders it headless.</li>
 * </ul>
 */
public final class StressChild {
    private StressChild() {}

    public static void main(String[] args) {
        List<String> out = args[0].equals("strokes") ? strokes(Path.of(args[1]), Path.of(args[2]))
                : texture(Integer.parseInt(args[1]), Path.of(args[2]), Integer.parseInt(args[3]));
        out.add("peakHeap " + peakHeap());
        out.add("maxHeap " + Runtime.getRuntime().maxMemory());
        System.out.println(String.join("\n", out));
    }

    static List<String> strokes(Path folder, Path outDir) {
        List<String> out = new ArrayList<>();
        long t0 = System.nanoTime();
        Painting p = PaintingFiles.open(folder);
        Surface s = SurfaceBuilder.build(p, ChainPresets.load("standard"), BuildOptions.defaults());
        long t1 = System.nanoTime();
        HeightMapFiles.write(s.heightMap(), outDir.resolve("height.png"), 16);
        NormalMapFiles.write(s.normalMap(), outDir.resolve("normal_gl.png"), YAxis.UP);
        out.add("strokes " + p.strokeCount());
        out.add("heightRange " + TestPaintings.heightRange(s.heightMap()));
        out.add(ms("buildMs", t1 - t0));
        out.add(ms("exportMs", System.nanoTime() - t1));
        return out;
    }

    static List<String> texture(int side, Path outDir, int renderSide) {
        List<String> out = new ArrayList<>();
        long t0 = System.nanoTime();
        Painting p = SyntheticPaintings.generate(side, side, side, 64, side);
        Surface s = SurfaceBuilder.build(p, ChainPresets.load("fast"), BuildOptions.defaults());
        long t1 = System.nanoTime();
        HeightMapFiles.write(s.heightMap(), outDir.resolve("height.png"), 16);
        NormalMapFiles.write(s.normalMap(), outDir.resolve("normal_gl.png"), YAxis.UP);
        long t2 = System.nanoTime();
        // the synthetic painting's colour costs three float planes; past 8192 px a gray image of the heights does the job
        RgbaImage colour = side > 8192 ? grayOf(s.heightMap().data(), side) : p.colour();
        try (OffscreenRenderer r = OffscreenRenderer.open();
             CanvasTextures t = r.upload(colour, s.normalMap(), notice -> out.add("notice " + notice))) {
            out.add("maxTexture " + r.maxTextureSize());
            RgbaImage lit = r.render(t, Shading.PHONG, Lighting.defaults(), renderSide, renderSide);
            out.add("litSpread " + spread(lit));
        }
        long t3 = System.nanoTime();
        if (side > 8192) {
            // as on a GL whose limit is half the canvas: the renderer must shrink, say so, and still draw
            try (OffscreenRenderer r = OffscreenRenderer.open(side / 2);
                 CanvasTextures t = r.upload(colour, s.normalMap(), notice -> out.add("limitedNotice " + notice))) {
                out.add("limitedSpread " + spread(r.render(t, Shading.PHONG, Lighting.defaults(), renderSide, renderSide)));
            }
        }
        out.add(ms("buildMs", t1 - t0));
        out.add(ms("exportMs", t2 - t1));
        out.add(ms("renderMs", t3 - t2));
        out.add(ms("limitedRenderMs", System.nanoTime() - t3));
        return out;
    }

    private static RgbaImage grayOf(float[] heights, int side) {
        int[] px = new int[heights.length];
        for (int i = 0; i < px.length; i++) {
            int g = 64 + Math.round(Math.max(0, Math.min(1, heights[i])) * 160);
            px[i] = 0xFF000000 | g << 16 | g << 8 | g;
        }
        return new RgbaImage(side, side, px);
    }

    /** Difference between the brightest and the darkest green in the image: 0 for a blank frame. */
    static int spread(RgbaImage image) {
        int lo = 255, hi = 0;
        for (int p : image.pixels()) {
            int g = p >> 8 & 0xFF;
            lo = Math.min(lo, g);
            hi = Math.max(hi, g);
        }
        return hi - lo;
    }

    private static String ms(String key, long nanos) {
        return String.format(Locale.ROOT, "%s %d", key, nanos / 1_000_000);
    }

    static long peakHeap() {
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans())
            if (pool.getType() == MemoryType.HEAP) peak += pool.getPeakUsage().getUsed();
        return peak;
    }

    /** The value of "key value" in a child's output, or null. */
    static String value(String output, String key) {
        for (String line : output.split("\n")) if (line.startsWith(key + " ")) return line.substring(key.length() + 1).trim();
        return null;
    }
}
