package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.filters.Blur;
import org.treps.filters.Clamp;
import org.treps.filters.DifferenceOfGaussians;
import org.treps.filters.EdgeDetector;
import org.treps.filters.Emboss;
import org.treps.filters.FilterChain;
import org.treps.filters.Grayscale;
import org.treps.filters.Invert;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.PaintBuildup;
import org.treps.filters.ScaleOffset;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;
import org.treps.filters.Threshold;
import org.treps.io.StrokeFileWriter;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.StrokeCursor;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.TextureFit;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;

/**
 * The seed's stress tests (report section 5.4.2), short variants; {@code -Pheavy} runs the long ones
 * (16384x16384 textures, 500,000 and 1,000,000 strokes, ten seed-sized paintings). The viewer test is
 * {@link ViewerStressTest}. Numbers go to docs/robustness.md.
 */
class StressTest {
    static final boolean HEAVY = Boolean.getBoolean("treps.test.heavy");
    @TempDir Path dir;

    @Test void s1_a_3000_pixel_painting_is_built_exported_and_rendered_headless() throws Exception {
        List<String> out = StressChild.texture(3000, dir, 1000);
        record("texture-3000", String.join("\n", out));
        assertThat(StressChild.value(String.join("\n", out), "litSpread")).isNotNull();
        assertThat(Integer.parseInt(StressChild.value(String.join("\n", out), "litSpread"))).as(out.toString()).isGreaterThan(20);
        assertThat(dir.resolve("height.png")).isNotEmptyFile();
        assertThat(dir.resolve("normal_gl.png")).isNotEmptyFile();
    }

    @Test void s1_beyond_the_texture_limit_the_renderer_shrinks_with_a_notice() {
        Painting p = SyntheticPaintings.generate(1500, 900, 400, 48, 3);
        Surface s = SurfaceBuilder.build(p, ChainPresets.load("fast"));
        List<String> notices = new ArrayList<>();
        RgbaImage limited, reference;
        try (OffscreenRenderer r = OffscreenRenderer.open(512)) {
            try (CanvasTextures t = r.upload(p.colour(), s.normalMap(), notices::add)) {
                limited = r.render(t, Shading.PHONG, Lighting.defaults(), 500, 300);
            }
        }
        try (OffscreenRenderer r = OffscreenRenderer.open();
             CanvasTextures t = r.upload(TextureFit.shrink(p.colour(), 3), TextureFit.shrink(s.normalMap(), 3), notices::add)) {
            reference = r.render(t, Shading.PHONG, Lighting.defaults(), 500, 300);
        }
        assertThat(notices).hasSize(1);
        assertThat(notices.get(0)).contains("limit of 512").contains("shrunk by 3").contains("500x300");
        assertThat(Images.problem(reference, limited, 1, 0, 1)).isNull();
        assertThat(StressChild.spread(limited)).isGreaterThan(20);
    }

    @Test void s1_heavy_16384_pixels_in_a_child_jvm() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(HEAVY, "-Pheavy");
        ChildJvm r = ChildJvm.run(13000, StressChild.class.getName(), "texture", "16384", dir.toString(), "2048");
        assertThat(r.code()).as(r.output()).isZero();
        record("texture-16384", r.output());
        assertThat(Integer.parseInt(StressChild.value(r.output(), "litSpread"))).as(r.output()).isGreaterThan(20);
        assertThat(StressChild.value(r.output(), "limitedNotice")).contains("limit of 8192").contains("shrunk by 2");
        assertThat(Integer.parseInt(StressChild.value(r.output(), "limitedSpread"))).as(r.output()).isGreaterThan(20);
    }

    @Test void s2_fifty_thousand_strokes_in_512_mb() throws Exception {
        strokesInSmallHeap(50_000);
    }

    @Test void s2_heavy_half_a_million_and_a_million_strokes_in_512_mb() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(HEAVY, "-Pheavy");
        strokesInSmallHeap(500_000);
        strokesInSmallHeap(1_000_000);
    }

    private void strokesInSmallHeap(int strokes) throws Exception {
        Painting p = SyntheticPaintings.generate(1200, 1200, strokes, 32, strokes);
        Path folder = dir.resolve("p" + strokes);
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, p.width(), p.height()); StrokeCursor c = p.strokes()) {
            w.colourImage(new RgbaImage(p.width(), p.height()));
            w.atlasPage(0, SyntheticPaintings.atlasPage(32, strokes));
            while (c.hasNext()) w.stroke(c.next());
        }
        Path out = Files.createDirectories(dir.resolve("out" + strokes));
        ChildJvm r = ChildJvm.run(512, StressChild.class.getName(), "strokes", folder.toString(), out.toString());
        assertThat(r.code()).as(r.output()).isZero();
        assertThat(StressChild.value(r.output(), "strokes")).isEqualTo(Integer.toString(strokes));
        assertThat(Double.parseDouble(StressChild.value(r.output(), "heightRange"))).isPositive();
        assertThat(out.resolve("height.png")).isNotEmptyFile();
        record("strokes-" + strokes, r.output());
    }

    @Test void s3_a_chain_of_more_than_twenty_filters() throws Exception {
        List<StrokeFilter> strokes = List.of(new Grayscale(Grayscale.Mode.AVERAGE), Blur.TYPE.defaults(), EdgeDetector.TYPE.defaults(),
                Invert.TYPE.defaults(), Blur.TYPE.defaults(), ScaleOffset.TYPE.defaults(), Clamp.TYPE.defaults(), Emboss.TYPE.defaults(),
                Threshold.TYPE.defaults(), Blur.TYPE.defaults(), PaintBuildup.TYPE.defaults());
        List<TextureFilter> texture = List.of(Blur.TYPE.defaults(), DifferenceOfGaussians.TYPE.defaults(), ScaleOffset.TYPE.defaults(),
                Clamp.TYPE.defaults(), Invert.TYPE.defaults(), Invert.TYPE.defaults(), Emboss.TYPE.defaults(), Blur.TYPE.defaults(),
                EdgeDetector.TYPE.defaults(), Clamp.TYPE.defaults(), Blur.TYPE.defaults(), NormalMapFilter.TYPE.defaults());
        FilterChain chain = new FilterChain(castAll(strokes), castAll(texture));
        Path file = dir.resolve("long-chain.xml");
        ChainFiles.write(chain, file);
        FilterChain back = ChainFiles.read(file);
        assertThat(back).isEqualTo(chain);
        assertThat(back.strokeFilters().size() + back.textureFilters().size()).isGreaterThan(20);
        Painting p = SyntheticPaintings.generate(HEAVY ? 1200 : 300, HEAVY ? 1200 : 200, HEAVY ? 5000 : 800, 32, 20);
        Surface s = SurfaceBuilder.build(p, back);
        assertThat(s.timings().steps()).hasSize(1 + strokes.size() + 1 + texture.size());
        assertThat(TestPaintings.heightRange(s.heightMap())).isPositive();
        assertThat(TestPaintings.tiltFromFlat(s.normalMap())).isPositive();
    }

    @Test void s4_ten_paintings_built_in_parallel_give_the_same_surfaces_as_one_by_one() throws Exception {
        int side = HEAVY ? 1200 : 320, strokes = HEAVY ? 5000 : 1500;
        List<Painting> paintings = new ArrayList<>();
        for (int i = 0; i < 10; i++) paintings.add(SyntheticPaintings.generate(side, side * 3 / 4, strokes, 32, 100 + i));
        FilterChain chain = ChainPresets.load("standard");
        ExecutorService pool = Executors.newFixedThreadPool(10);
        List<Future<Surface>> parallel = new ArrayList<>();
        try {
            for (Painting p : paintings) parallel.add(pool.submit(() -> SurfaceBuilder.build(p, chain, BuildOptions.defaults().withThreads(2))));
            for (int i = 0; i < 10; i++) {
                Surface alone = SurfaceBuilder.build(paintings.get(i), chain, BuildOptions.defaults().withThreads(1));
                Surface together = parallel.get(i).get();
                assertThat(Arrays.equals(together.heightMap().data(), alone.heightMap().data())).as("painting " + i).isTrue();
                assertThat(together.normalMap()).isEqualTo(alone.normalMap());
            }
        } finally {
            pool.shutdownNow();
        }
    }

    /** Keeps a run's numbers under target/robustness/ for docs/robustness.md. */
    private static void record(String name, String output) throws java.io.IOException {
        Path folder = Files.createDirectories(Path.of("target", "robustness"));
        Files.writeString(folder.resolve(name + ".txt"), output + "\n");
    }

    @SuppressWarnings("unchecked")
    private static <T> List<T> castAll(List<?> filters) {
        return (List<T>) filters;
    }
}
