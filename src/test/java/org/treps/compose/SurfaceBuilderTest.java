package org.treps.compose;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.treps.filters.Blur;
import org.treps.filters.DifferenceOfGaussians;
import org.treps.filters.EdgeDetector;
import org.treps.filters.FilterChain;
import org.treps.filters.Grayscale;
import org.treps.filters.Invert;
import org.treps.filters.NormalMapFilter;
import org.treps.model.YAxis;
import org.treps.filters.PaintBuildup;
import org.treps.filters.StrokeField;
import org.treps.filters.StrokeFilter;
import org.treps.filters.StrokeInfo;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;
import org.treps.model.StrokeImageSource;
import org.treps.model.StrokeSource;

class SurfaceBuilderTest {
    static final FilterChain STANDARD = new FilterChain(
            List.of(new Grayscale(), new EdgeDetector(), new PaintBuildup()), List.of(new NormalMapFilter()), 0.4);
    static final FilterChain COMPLEX = new FilterChain(
            List.of(new Grayscale(), new DifferenceOfGaussians(), new PaintBuildup()), List.of(new NormalMapFilter(), new Blur()), 0.4);

    @Test
    void any_thread_count_gives_bit_identical_surfaces() {
        Painting p = SyntheticPaintings.generate(200, 150, 400, 32, 5);
        for (FilterChain chain : List.of(STANDARD, COMPLEX)) {
            Surface one = SurfaceBuilder.build(p, chain, BuildOptions.defaults().withThreads(1));
            for (int threads : new int[] {2, 3, 8}) {
                Surface many = SurfaceBuilder.build(p, chain, BuildOptions.defaults().withThreads(threads));
                assertThat(many.heightMap()).as(threads + " threads").isEqualTo(one.heightMap());
                assertThat(many.normalMap()).as(threads + " threads").isEqualTo(one.normalMap());
            }
        }
    }

    @Test
    void equals_a_naive_paint_order_blend_of_the_filtered_strokes() {
        Painting p = SyntheticPaintings.generate(80, 60, 120, 24, 9);
        HeightMap built = SurfaceBuilder.build(p, STANDARD, BuildOptions.defaults().withThreads(2)).heightMap();
        double[] canvas = new double[80 * 60];
        int index = 0;
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                StrokeField f = StrokeField.of(s.image(), new StrokeInfo(s.id(), index++, p.strokeCount()));
                for (StrokeFilter sf : STANDARD.strokeFilters()) f = sf.apply(f);
                for (int y = 0; y < s.height(); y++)
                    for (int x = 0; x < s.width(); x++) {
                        int cx = s.x() + x, cy = s.y() + y;
                        if (cx < 0 || cy < 0 || cx >= 80 || cy >= 60) continue;
                        double a = f.coverage()[y * s.width() + x] * 0.4;
                        canvas[cy * 80 + cx] = canvas[cy * 80 + cx] * (1 - a) + f.value()[y * s.width() + x] * a;
                    }
            }
        }
        for (int i = 0; i < canvas.length; i++) assertThat((double) built.data()[i]).isCloseTo(canvas[i], within(1e-5));
    }

    @Test
    void an_opaque_stroke_at_alpha_1_replaces_the_canvas_and_is_clipped_at_the_edges() {
        int[] px = new int[4 * 3];
        java.util.Arrays.fill(px, 0xFF996633);
        RgbaImage page = new RgbaImage(4, 3, px);
        List<Stroke> strokes = new ArrayList<>();
        strokes.add(new SimpleStroke(new Stroke.Placement(0, 0, -2, -1, 4, 3, 0, 0, 0, -1), StrokeImageSource.inMemory(List.of(page))));
        strokes.add(new SimpleStroke(new Stroke.Placement(1, 1, 4, 3, 4, 3, 0, 0, 0, -1), StrokeImageSource.inMemory(List.of(page))));
        Painting p = new Painting("two", null, 6, 5, () -> new RgbaImage(6, 5), StrokeSource.inMemory(strokes, 1));
        FilterChain gray = new FilterChain(List.of(new Grayscale()), List.of(), 1.0);
        HeightMap h = SurfaceBuilder.build(p, gray).heightMap();
        float g = (0x99 + 0x66 + 0x33) / 3f / 255f;
        for (int y = 0; y < 5; y++)
            for (int x = 0; x < 6; x++) {
                boolean covered = (x < 2 && y < 2) || (x >= 4 && y >= 3);
                assertThat(h.get(x, y)).as(x + "," + y).isCloseTo(covered ? g : 0f, within(1e-6f));
            }
    }

    @Test
    void a_plain_image_or_a_chain_without_stroke_filters_starts_from_the_grayscale() {
        Painting strokes = SyntheticPaintings.small();
        Painting image = Painting.ofImage("img", null, strokes.colour());
        FilterChain simple = new FilterChain(List.of(), List.of(new Grayscale(), new NormalMapFilter()));
        float[] expected = Grayscale.Mode.AVERAGE.gray(strokes.colour());
        assertThat(SurfaceBuilder.build(image, simple).heightMap().data()).containsExactly(expected);
        assertThat(SurfaceBuilder.build(strokes, simple).heightMap().data()).containsExactly(expected);
        FilterChain luminance = new FilterChain(List.of(), List.of(new Grayscale(Grayscale.Mode.LUMINANCE)));
        assertThat(SurfaceBuilder.build(image, luminance).heightMap().data()).containsExactly(Grayscale.Mode.LUMINANCE.gray(strokes.colour()));
    }

    /** The heights alone (an STL export) are the full build's, height filters before the NormalMap included and normal filters after it skipped. */
    @Test
    void the_height_map_alone_is_the_full_builds_height_map() {
        Painting strokes = SyntheticPaintings.generate(120, 90, 200, 24, 4);
        FilterChain heightThenNormals = new FilterChain(STANDARD.strokeFilters(), List.of(new Invert(), new NormalMapFilter(), new Blur()), 0.4);
        for (FilterChain chain : List.of(STANDARD, COMPLEX, heightThenNormals)) {
            for (Painting p : List.of(strokes, Painting.ofImage("img", null, strokes.colour())))
                assertThat(SurfaceBuilder.heightMap(p, chain, BuildOptions.defaults())).isEqualTo(SurfaceBuilder.build(p, chain).heightMap());
        }
        assertThat(SurfaceBuilder.heightMap(strokes, heightThenNormals, BuildOptions.defaults()))
                .as("the Invert before the NormalMap ran").isNotEqualTo(SurfaceBuilder.heightMap(strokes, STANDARD, BuildOptions.defaults()));
    }

    @Test
    void a_chain_without_normal_map_filter_gets_the_default_normals() {
        Painting p = SyntheticPaintings.small();
        Surface s = SurfaceBuilder.build(p, new FilterChain(List.of(new Grayscale()), List.of()));
        assertThat(s.normalMap()).isEqualTo(new NormalMapFilter().normals(s.heightMap()));
        assertThat(s.timings().steps()).extracting(FilterTiming::step).contains("NormalMap (default)");
    }

    @Test
    void a_build_with_switched_off_filters_equals_the_build_without_them() {
        Painting p = SyntheticPaintings.generate(120, 90, 200, 24, 3);
        FilterChain with = new FilterChain(List.of(new Grayscale(), new Blur(3, Blur.Weighting.BOX), new EdgeDetector(), new PaintBuildup()),
                List.of(new Invert(), new NormalMapFilter(), new Blur()), 0.4, java.util.Set.of(1), java.util.Set.of(0, 2));
        FilterChain without = STANDARD;
        Surface a = SurfaceBuilder.build(p, with), b = SurfaceBuilder.build(p, without);
        assertThat(a.heightMap()).isEqualTo(b.heightMap());
        assertThat(a.normalMap()).isEqualTo(b.normalMap());
        // and they really would change the surface when on
        assertThat(SurfaceBuilder.build(p, new FilterChain(with.strokeFilters(), with.textureFilters(), 0.4)).heightMap())
                .isNotEqualTo(b.heightMap());
        assertThat(a.timings().steps()).extracting(FilterTiming::step).doesNotContain("Blur", "Invert");
        // everything off: no stroke filters run, so the start is the colour's grayscale
        FilterChain allOff = new FilterChain(STANDARD.strokeFilters(), List.of(), 0.4, java.util.Set.of(0, 1, 2), java.util.Set.of());
        assertThat(allOff.hasStrokeFilters()).isFalse();
        assertThat(SurfaceBuilder.build(p, allOff).heightMap()).isEqualTo(SurfaceBuilder.build(p, FilterChain.EMPTY).heightMap());
    }

    @Test
    void filters_after_the_normal_map_act_on_the_normals_not_the_height() {
        Painting p = SyntheticPaintings.small();
        Surface plain = SurfaceBuilder.build(p, STANDARD);
        Surface blurred = SurfaceBuilder.build(p, STANDARD.withTextureFilters(List.of(new NormalMapFilter(), new Blur(2, Blur.Weighting.BOX))));
        assertThat(blurred.heightMap()).isEqualTo(plain.heightMap());
        assertThat(blurred.normalMap()).isEqualTo(new Blur(2, Blur.Weighting.BOX).apply(plain.normalMap()));
    }

    @Test
    void reports_progress_live_views_and_timings_of_every_filter() {
        Painting p = SyntheticPaintings.generate(64, 48, 300, 16, 3);
        AtomicLong last = new AtomicLong(-1);
        AtomicInteger views = new AtomicInteger();
        BuildOptions o = BuildOptions.defaults().withThreads(2)
                .withProgress((done, total) -> last.set(done))
                .withLiveView((partial, done, total) -> {
                    assertThat(partial.width()).isEqualTo(64);
                    views.incrementAndGet();
                }, 100);
        Surface s = SurfaceBuilder.build(p, STANDARD, o);
        assertThat(last.get()).isEqualTo(300);
        assertThat(views.get()).isEqualTo(3);
        assertThat(s.timings().steps()).extracting(FilterTiming::step)
                .containsExactly("read strokes", "Grayscale", "EdgeDetector", "PaintBuildup", "composite", "NormalMap");
        assertThat(s.timings().format()).contains("PaintBuildup").contains("total (wall)");
        assertThat(s.yAxis()).isEqualTo(YAxis.UP);
    }

    @Test
    void cancelling_stops_the_build() {
        Painting p = SyntheticPaintings.generate(64, 48, 5000, 16, 3);
        AtomicLong seen = new AtomicLong();
        BuildOptions o = BuildOptions.defaults().withThreads(2).withProgress((d, t) -> seen.set(d)).withCancel(() -> seen.get() >= 128);
        assertThatThrownBy(() -> SurfaceBuilder.build(p, STANDARD, o)).isInstanceOf(BuildCancelledException.class);
        assertThat(seen.get()).isLessThan(5000);
    }

    @Test
    void the_stroke_stamp_preview_is_what_an_opaque_stroke_leaves_on_the_canvas() {
        int[] px = new int[9 * 7];
        java.util.SplittableRandom r = new java.util.SplittableRandom(4);
        for (int i = 0; i < px.length; i++) px[i] = 0xFF000000 | r.nextInt(0x1000000);
        RgbaImage page = new RgbaImage(9, 7, px);
        Stroke s = new SimpleStroke(new Stroke.Placement(3, 0, 0, 0, 9, 7, 0, 0, 0, -1), StrokeImageSource.inMemory(List.of(page)));
        Painting p = new Painting("one", null, 9, 7, () -> page, StrokeSource.inMemory(List.of(s), 1));
        FilterChain opaque = STANDARD.withStrokeAlpha(1);
        HeightMap stamp = SurfaceBuilder.strokeStamp(page, new StrokeInfo(3, 0, 1), opaque);
        assertThat(SurfaceBuilder.build(p, opaque).heightMap()).isEqualTo(stamp);
    }

    @Test
    void flat_result_gives_flat_normals() {
        Painting empty = Painting.ofImage("black", null, new RgbaImage(5, 4));
        assertThat(SurfaceBuilder.build(empty, STANDARD).normalMap()).isEqualTo(NormalMap.flat(5, 4));
    }

    @Test
    void strokes_stream_in_bounded_memory() throws Exception {
        // 100,000 strokes on 2048^2 in a 256 MB child JVM by default; a million on 4096^2 in 512 MB with -Pheavy
        boolean heavy = Boolean.getBoolean("treps.test.heavy");
        String strokes = heavy ? "1000000" : "100000", side = heavy ? "4096" : "2048", heap = heavy ? "-Xmx512m" : "-Xmx256m";
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), heap,
                "-cp", System.getProperty("java.class.path"), MillionStrokeBuild.class.getName(), strokes, side)
                .redirectErrorStream(true).start();
        String output = new String(p.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        assertThat(p.waitFor()).as(output).isZero();
    }
}
