package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.function.IntUnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.filters.FilterChain;
import org.treps.model.YAxis;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.track.HeadTracker;

/**
 * The seed's ten monkey tests (report section 5.4.1), through the command line and the library. The random-chain
 * test (number 7) is {@link RandomChainPropertyTest}. The seed failed 3, 4 and 8; here all must pass.
 */
class MonkeyTest {
    @TempDir Path dir;

    private static void assertOneLineError(Cli r, String... fragments) {
        assertThat(r.code()).as(r.toString()).isEqualTo(3);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.errLines().get(0)).startsWith("treps: ").doesNotContain("Exception").contains(fragments);
    }

    @Test void m1_an_invalid_stroke_file_is_refused_in_one_line_and_nothing_changes() throws Exception {
        Path folder = TestPaintings.smallFolder(dir, "painting");
        Path xml = folder.resolve(StrokeFileWriter.XML_NAME);
        byte[] whole = Files.readAllBytes(xml);
        Files.write(xml, java.util.Arrays.copyOf(whole, whole.length / 2));
        Path outDir = Files.createDirectories(dir.resolve("out"));
        Files.writeString(outDir.resolve("h.png"), "previous height map");
        Files.writeString(outDir.resolve("n.png"), "previous normal map");
        Map<Path, byte[]> before = TestPaintings.snapshot(dir);

        Cli r = Cli.run("build", folder.toString(), "--height", outDir.resolve("h.png").toString(), "--normal", outDir.resolve("n.png").toString());
        assertOneLineError(r, "painting.xml");
        assertThat(TestPaintings.snapshot(dir)).as("every file as it was, nothing added").containsExactlyEntriesOf(before);
        assertThatThrownBy(() -> PaintingFiles.open(folder)).isInstanceOf(BadInputException.class).hasMessageContaining("painting.xml");
    }

    @Test void m2_a_stroke_file_without_strokes_gives_a_flat_surface() throws Exception {
        Painting painted = SyntheticPaintings.small();
        Path folder = dir.resolve("empty");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, painted.width(), painted.height())) {
            w.colourImage(painted.colour()); // a busy colour image: its grayscale must not leak into the surface
            w.atlasPage(0, SyntheticPaintings.atlasPage(24, 2010));
        }
        Surface s = SurfaceBuilder.build(PaintingFiles.open(folder), ChainPresets.load("standard"));
        assertThat(TestPaintings.heightRange(s.heightMap())).isZero();
        assertThat(TestPaintings.tiltFromFlat(s.normalMap())).isLessThan(1e-6);

        Path h = dir.resolve("h.png"), n = dir.resolve("n.png");
        Cli r = Cli.run("build", folder.toString(), "--height", h.toString(), "--normal", n.toString(), "--bits", "16");
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(TestPaintings.heightRange(HeightMapFiles.read(h, painted.width(), painted.height()))).isZero();
        assertThat(TestPaintings.tiltFromFlat(NormalMapFiles.read(n, painted.width(), painted.height(), YAxis.UP))).isLessThan(1.5 / 127.5);
    }

    @Test void m3_a_normal_map_of_the_wrong_size_is_refused_naming_both_sizes() {
        Path colour = dir.resolve("colour.png"), normal = dir.resolve("normal_gl.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), colour);
        NormalMapFiles.write(NormalMap.flat(48, 32), normal, YAxis.UP);

        assertThatThrownBy(() -> NormalMapFiles.read(normal, 96, 64, YAxis.UP))
                .isInstanceOf(BadInputException.class).hasMessageContaining("48x32").hasMessageContaining("96x64");
        Path out = dir.resolve("lit.png");
        assertOneLineError(Cli.run("render", "--colour", colour.toString(), "--normal", normal.toString(), "--out", out.toString()),
                "48x32", "96x64", "normal_gl.png");
        assertThat(out).doesNotExist();
    }

    @Test void m4_random_rgb_is_refused_as_not_a_normal_map() {
        SplittableRandom rnd = new SplittableRandom(4);
        int[] px = new int[96 * 64];
        for (int i = 0; i < px.length; i++) px[i] = 0xFF000000 | rnd.nextInt(0x1000000);
        Path colour = dir.resolve("colour.png"), noise = dir.resolve("noise.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), colour);
        ImageFiles.writePng(new RgbaImage(96, 64, px), noise);

        assertThatThrownBy(() -> NormalMapFiles.read(noise, 96, 64, YAxis.UP))
                .isInstanceOf(BadInputException.class).hasMessageContaining("not a normal map");
        Path out = dir.resolve("lit.png");
        assertOneLineError(Cli.run("render", "--colour", colour.toString(), "--normal", noise.toString(), "--out", out.toString()),
                "noise.png", "not a normal map");
        assertThat(out).doesNotExist();
        // a real normal map of the same size still passes both doors
        Path real = dir.resolve("real_gl.png");
        NormalMapFiles.write(SurfaceBuilder.build(SyntheticPaintings.small(), ChainPresets.load("standard")).normalMap(), real, YAxis.UP);
        assertThat(NormalMapFiles.read(real, 96, 64, YAxis.UP).width()).isEqualTo(96);
        assertThat(Cli.run("render", "--colour", colour.toString(), "--normal", real.toString(), "--out", out.toString()).code()).isZero();
    }

    @Test void m5_strokes_at_alpha_zero_give_a_flat_surface() throws Exception {
        Path folder = TestPaintings.smallFolder(dir, "painting");
        Path chain = dir.resolve("alpha0.xml");
        ChainFiles.write(ChainPresets.load("standard").withStrokeAlpha(0), chain);
        Path h = dir.resolve("h.png");
        Cli r = Cli.run("build", folder.toString(), "--chain", chain.toString(), "--height", h.toString(), "--bits", "16");
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(TestPaintings.heightRange(HeightMapFiles.read(h, 96, 64))).isZero();

        // and strokes whose own pixels are fully transparent, with the chain's usual alpha
        IntUnaryOperator clear = p -> p & 0x00FFFFFF;
        Path clearFolder = TestPaintings.folder(dir, "clear", SyntheticPaintings.small(), 24, 2010, clear);
        Surface s = SurfaceBuilder.build(PaintingFiles.open(clearFolder), ChainPresets.load("standard"));
        assertThat(TestPaintings.heightRange(s.heightMap())).isZero();
        assertThat(TestPaintings.tiltFromFlat(s.normalMap())).isLessThan(1e-6);
    }

    @Test void m6_lighting_without_a_surface_model_renders_a_flat_lit_canvas() {
        RgbaImage colour = SyntheticPaintings.small().colour();
        Path c = dir.resolve("colour.png"), n = dir.resolve("flat_gl.png"), out = dir.resolve("lit.png");
        ImageFiles.writePng(colour, c);
        NormalMapFiles.write(NormalMap.flat(96, 64), n, YAxis.UP);
        Cli r = Cli.run("render", "--colour", c.toString(), "--normal", n.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.err()).isEmpty();
        RgbaImage expected = ReferenceRenderer.render(colour, NormalMap.flat(96, 64), Shading.PHONG, Lighting.defaults());
        assertThat(Images.problem(expected, ImageFiles.read(out), 2, 0.002, 24)).isNull();
    }

    @Test void m8_tracking_without_a_camera_says_so_and_the_process_lives_on() throws Exception {
        Path settings = dir.resolve("none.properties");
        Cli r = Cli.run("track", "--camera", "97", "--seconds", "1", "--settings", settings.toString());
        assertOneLineError(r, "No camera found at index 97");

        try (HeadTracker tracker = HeadTracker.forCamera(CameraSettings.defaults().withCameraIndex(97))) {
            tracker.start();
            long deadline = System.nanoTime() + 20_000_000_000L;
            while (tracker.isRunning() && System.nanoTime() < deadline) Thread.sleep(20);
            assertThat(tracker.isRunning()).isFalse();
            assertThat(tracker.failure()).contains("No camera found at index 97");
        }
        // still alive: the next command runs as usual
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        Cli after = Cli.run("build", png.toString(), "--chain", "fast", "--height", dir.resolve("h.png").toString());
        assertThat(after.code()).as(after.toString()).isZero();
    }

    @Test void m9_an_empty_chain_round_trips_as_an_empty_chain() throws Exception {
        Path file = dir.resolve("empty-chain.xml");
        ChainFiles.write(FilterChain.EMPTY, file);
        FilterChain back = ChainFiles.read(file);
        assertThat(back).isEqualTo(FilterChain.EMPTY);
        assertThat(back.strokeFilters()).isEmpty();
        assertThat(back.textureFilters()).isEmpty();
        Path bare = dir.resolve("bare.xml");
        Files.writeString(bare, "<chain version=\"1\"/>");
        assertThat(ChainFiles.read(bare)).isEqualTo(FilterChain.EMPTY);

        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        Cli r = Cli.run("build", png.toString(), "--chain", file.toString(), "--height", dir.resolve("h.png").toString());
        assertThat(r.code()).as(r.toString()).isZero();
    }

    @Test void m10_an_invalid_chain_is_refused_naming_the_problem() throws Exception {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        String[][] cases = {
                {"not-xml.xml", "this is not XML", "not a chain file"},
                {"empty-file.xml", "", "chain file is empty"},
                {"unknown-filter.xml", "<chain version=\"1\"><strokes><filter name=\"Sharpen\"/></strokes></chain>", "unknown filter 'Sharpen'"},
                {"out-of-range.xml", "<chain version=\"1\"><strokes><filter name=\"Blur\"><param name=\"level\" value=\"-3\"/></filter></strokes></chain>", "level"},
                {"wrong-root.xml", "<painting version=\"1\"/>", "not <chain>"},
                {"version.xml", "<chain version=\"7\"/>", "version 7"},
                {"truncated.xml", "<chain version=\"1\"><strokes><filter name=\"Bl", "not a chain file"},
        };
        for (String[] c : cases) {
            Path file = dir.resolve(c[0]);
            Files.writeString(file, c[1]);
            assertThatThrownBy(() -> ChainFiles.read(file)).as(c[0]).isInstanceOf(BadInputException.class)
                    .hasMessageContaining(file.toString()).hasMessageContaining(c[2]);
            Path out = dir.resolve(c[0] + "-h.png");
            assertOneLineError(Cli.run("build", png.toString(), "--chain", file.toString(), "--height", out.toString()), c[0], c[2]);
            assertThat(out).doesNotExist();
        }
    }
}
