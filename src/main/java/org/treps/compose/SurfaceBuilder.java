package org.treps.compose;

import java.util.ArrayList;
import java.util.List;
import org.treps.filters.FilterChain;
import org.treps.filters.Grayscale;
import org.treps.filters.NormalMapFilter;
import org.treps.model.YAxis;
import org.treps.filters.NormalsFilter;
import org.treps.filters.StrokeField;
import org.treps.filters.StrokeFilter;
import org.treps.filters.StrokeInfo;
import org.treps.filters.TextureFilter;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

/**
 * Turns a painting into a {@link Surface} through a {@link FilterChain}:
 * <ol>
 * <li>a stroke painting (even one with no strokes) and a chain with stroke filters: every stroke's stamp blended
 *     in paint order onto a zero canvas, so no strokes means a flat surface; otherwise (a plain image, or a chain
 *     without stroke filters) the colour image's grayscale, in the
 *     mode of the chain's first texture Grayscale filter (average when it has none);</li>
 * <li>the texture filters in order; those after the NormalMap filter act on the normal map;</li>
 * <li>a chain without a NormalMap filter gets the default one's normals.</li>
 * </ol>
 * Switched-off filters are skipped, as if the chain did not hold them.
 * When {@link BuildOptions#colour()} asks, the strokes' colours are composited in the same paint-order pass
 * (a pass of their own when the chain has no stroke filters); a plain image's colour is the image itself.
 * Thread-safe: builds share nothing. The painting and chain are not modified.
 */
public final class SurfaceBuilder {
    private SurfaceBuilder() {}

    public static Surface build(Painting painting, FilterChain chain) {
        return build(painting, chain, BuildOptions.defaults());
    }

    /** The convention of the normal map a build through {@code chain} gives ({@link Surface#yAxis()}), known before building. */
    public static YAxis yAxisOf(FilterChain chain) {
        NormalMapFilter nm = chain.enabledOnly().normalMapFilter();
        return (nm != null ? nm : new NormalMapFilter()).yAxis();
    }

    /** @throws BuildCancelledException when {@code options.cancelled()} turns true mid-build */
    public static Surface build(Painting painting, FilterChain given, BuildOptions options) {
        if (painting.measured() != null) return measured(painting, options);
        FilterChain chain = given.enabledOnly();
        long start = System.nanoTime();
        List<FilterTiming> timings = new ArrayList<>();
        Start s = start(painting, chain, options, timings);
        Textured t = texture(s.height(), chain, options, painting.strokeCount(), timings);
        NormalMapFilter nm = t.filter();
        return new Surface(t.height(), t.normals(), nm.yAxis(), new Timings(timings, System.nanoTime() - start), s.colour());
    }

    /**
     * The height map {@link #build} gives, without the normal map or any colour: the filters from the chain's
     * NormalMap on act on normals only, so they are skipped (an STL export needs nothing else; docs/performance.md,
     * "Meshes against a native peer").
     *
     * @throws BuildCancelledException when {@code options.cancelled()} turns true mid-build
     */
    public static HeightMap heightMap(Painting painting, FilterChain given, BuildOptions options) {
        if (painting.measured() != null) return painting.measured().heights();
        FilterChain chain = given.enabledOnly();
        HeightMap height = start(painting, chain, options.withColour(null), new ArrayList<>()).height();
        for (TextureFilter f : chain.textureFilters()) {
            if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(painting.strokeCount());
            if (f instanceof NormalMapFilter) break;
            height = f.apply(height);
        }
        return height;
    }

    /**
     * A capture's measured maps, as they are: no chain runs on them (they are the surface, not a guess at it).
     * The colour asked for is the capture's albedo.
     */
    private static Surface measured(Painting painting, BuildOptions options) {
        long start = System.nanoTime();
        org.treps.model.MeasuredSurface m = painting.measured();
        Surface s = new Surface(m.heights(), m.normals(), YAxis.UP, new Timings(List.of(), System.nanoTime() - start),
                options.colour() != null ? painting.colour() : null);
        options.progress().update(1, 1);
        return s;
    }

    private record Start(HeightMap height, RgbaImage colour) {}

    /** Step 1: the starting height (and the colour when the options ask for it). */
    private static Start start(Painting painting, FilterChain chain, BuildOptions options, List<FilterTiming> timings) {
        HeightMap height;
        RgbaImage colour = null;
        // a stroke file without strokes is an unpainted canvas, not a photo: its colour image must not become relief
        if (chain.hasStrokeFilters() && !painting.isPlainImage()) {
            StrokeCompositor compositor = new StrokeCompositor(chain.strokeFilters(), chain.strokeAlpha(), options);
            height = compositor.compose(painting);
            long n = painting.strokeCount();
            timings.add(new FilterTiming("strokes", "read strokes", compositor.readNanos(), n));
            for (int i = 0; i < chain.strokeFilters().size(); i++)
                timings.add(new FilterTiming("strokes", chain.strokeFilters().get(i).name(), compositor.filterNanos(i), n));
            timings.add(new FilterTiming("strokes", "composite", compositor.blendNanos(), n));
            if (options.colour() != null) {
                long t0 = System.nanoTime();
                colour = compositor.colourImage();
                timings.add(new FilterTiming("strokes", "colour " + options.colour().mix().label, compositor.colourNanos() + System.nanoTime() - t0, n));
            }
        } else {
            if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(0);
            long t0 = System.nanoTime();
            Grayscale.Mode mode = startMode(chain);
            // a 16-bit image starts from its 16-bit gray: the 8-bit colour would cut a gentle ramp into terraces
            float[] startHeights = painting.deepColour() != null ? mode.gray(painting.deepColour()) : mode.gray(painting.colour());
            height = new HeightMap(painting.width(), painting.height(), startHeights);
            timings.add(new FilterTiming("texture", "start from grayscale", System.nanoTime() - t0, 1));
            if (options.colour() != null) {
                long t1 = System.nanoTime();
                colour = painting.isPlainImage() ? painting.colour() : ColourPass.composite(painting, options);
                timings.add(new FilterTiming("strokes", "colour " + options.colour().mix().label, System.nanoTime() - t1, painting.strokeCount()));
            }
        }
        return new Start(height, colour);
    }

    /**
     * The strokes' colours alone, composited as {@code options.colour()} says (which must not be null), without the
     * heights: what the GUI shows when only the colour choice changed. A plain image's colour is the image itself.
     *
     * @throws BuildCancelledException when {@code options.cancelled()} turns true between strokes
     */
    public static RgbaImage colour(Painting painting, BuildOptions options) {
        if (options.colour() == null) throw new IllegalArgumentException("no colour choice in the build options");
        return painting.isPlainImage() ? painting.colour() : ColourPass.composite(painting, options);
    }

    /**
     * The normal map {@code given}'s texture filters make of {@code height}, as a build would: the lit
     * live view of a canvas still being painted ({@link LiveNormals}). Not modified.
     */
    public static NormalMap normalsOf(HeightMap height, FilterChain given) {
        return texture(height, given.enabledOnly(), BuildOptions.defaults(), 0, new ArrayList<>()).normals();
    }

    private record Textured(HeightMap height, NormalMap normals, NormalMapFilter filter) {}

    /** Steps 2 and 3: the texture filters in order, then the default normals when the chain has no NormalMap. */
    private static Textured texture(HeightMap height, FilterChain chain, BuildOptions options, long strokes, List<FilterTiming> timings) {
        NormalMap normals = null;
        for (TextureFilter f : chain.textureFilters()) {
            if (options.cancelled().getAsBoolean()) throw new BuildCancelledException(strokes);
            long t0 = System.nanoTime();
            if (normals != null) normals = ((NormalsFilter) f).apply(normals);
            else if (f instanceof NormalMapFilter nm) normals = nm.normals(height);
            else height = f.apply(height);
            timings.add(new FilterTiming("texture", f.name(), System.nanoTime() - t0, 1));
        }
        NormalMapFilter nm = chain.normalMapFilter();
        if (normals == null) {
            long t0 = System.nanoTime();
            nm = new NormalMapFilter();
            normals = nm.normals(height);
            timings.add(new FilterTiming("texture", "NormalMap (default)", System.nanoTime() - t0, 1));
        }
        return new Textured(height, normals, nm);
    }

    /**
     * One stroke's height stamp under {@code chain}, as the compositor would blend it (values clamped to
     * 0..1, before coverage and stroke alpha): a preview for the GUI's filter editor.
     *
     * @param image the stroke's pixels, not modified
     */
    public static HeightMap strokeStamp(RgbaImage image, StrokeInfo info, FilterChain chain) {
        StrokeField field = StrokeField.of(image, info);
        for (StrokeFilter f : chain.enabledOnly().strokeFilters()) field = f.apply(field);
        float[] v = field.value(), out = new float[v.length];
        for (int i = 0; i < v.length; i++) out[i] = v[i] < 0 ? 0 : (v[i] > 1 ? 1 : v[i]);
        return new HeightMap(image.width(), image.height(), out);
    }

    private static Grayscale.Mode startMode(FilterChain chain) {
        for (TextureFilter f : chain.textureFilters()) if (f instanceof Grayscale g) return g.mode();
        return Grayscale.Mode.AVERAGE;
    }
}
