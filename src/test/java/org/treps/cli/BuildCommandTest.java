package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.ImageFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.YAxis;
import org.treps.model.Painting;
import org.treps.model.StrokeCursor;

/** {@code treps build} through {@link Main#run}, on a stroke folder written to disk and on a plain image. */
class BuildCommandTest {
    @TempDir Path dir;
    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();
    private PrintStream savedOut;
    private PrintStream savedErr;

    @BeforeEach void capture() {
        savedOut = System.out;
        savedErr = System.err;
        System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @AfterEach void restore() {
        System.setOut(savedOut);
        System.setErr(savedErr);
    }

    private Path strokeFolder() {
        Painting p = SyntheticPaintings.small();
        Path folder = dir.resolve("small");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, p.width(), p.height()); StrokeCursor c = p.strokes()) {
            w.colourImage(p.colour());
            w.atlasPage(0, SyntheticPaintings.atlasPage(24, 2010));
            while (c.hasNext()) w.stroke(c.next());
        }
        return folder;
    }

    @Test void builds_a_stroke_folder_and_prints_every_filter_time() throws Exception {
        Path folder = strokeFolder();
        Path h1 = dir.resolve("one/h.png"), n1 = dir.resolve("one/n.png"), h2 = dir.resolve("two/h.png"), n2 = dir.resolve("two/n.png");
        assertThat(Main.run("build", folder.toString(), "--height", h1.toString(), "--normal", n1.toString(), "--bits", "16", "--threads", "1"))
                .isEqualTo(Main.OK);
        assertThat(Main.run("build", folder.toString(), "--height", h2.toString(), "--normal", n2.toString(), "--bits", "16", "--threads", "2"))
                .isEqualTo(Main.OK);
        assertThat(err.toString(StandardCharsets.UTF_8)).isEmpty();
        assertThat(Files.readAllBytes(h2)).as("--threads 1 and 2 give the same height file").isEqualTo(Files.readAllBytes(h1));
        assertThat(Files.readAllBytes(n2)).isEqualTo(Files.readAllBytes(n1));
        String text = out.toString(StandardCharsets.UTF_8);
        assertThat(text).contains("60 strokes, chain standard").contains("Grayscale").contains("EdgeDetector").contains("PaintBuildup")
                .contains("NormalMap").contains("total (wall)").contains("(16-bit)");
    }

    @Test void a_plain_image_with_the_directx_convention() {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        Path normal = dir.resolve("photo_normal_dx.png");
        assertThat(Main.run("build", png.toString(), "--chain", "simple", "--normal", normal.toString(), "--normal-y", "down")).isEqualTo(Main.OK);
        assertThat(NormalMapFiles.recordedConvention(normal)).isEqualTo(YAxis.DOWN);
        assertThat(out.toString(StandardCharsets.UTF_8)).contains("0 strokes").contains("start from grayscale").contains("down, DirectX");
    }

    @Test void without_outputs_it_writes_both_maps_under_suggested_names() {
        Path folder = strokeFolder();
        Path out = dir.resolve("out");
        org.treps.compose.Surface s = org.treps.compose.SurfaceBuilder.build(org.treps.io.PaintingFiles.open(folder),
                org.treps.io.chain.ChainPresets.load("fast"));
        List<Path> written = org.treps.io.maps.SurfaceFiles.write(s, out, "small", 8, null, folder);
        assertThat(written).containsExactly(out.resolve("small_height.png"), out.resolve("small_normal_gl.png"));
        for (Path p : written) assertThat(p).exists();
    }

    @Test void refuses_to_overwrite_the_painting() {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        assertThat(Main.run("build", png.toString(), "--height", png.toString())).isEqualTo(Main.BAD_INPUT);
        List<String> lines = err.toString(StandardCharsets.UTF_8).lines().toList();
        assertThat(lines).hasSize(1);
        assertThat(lines.get(0)).startsWith("treps: ").contains("refusing to overwrite an input");
    }

    @Test void a_bad_chain_file_is_bad_input_and_bad_options_are_usage_errors() throws Exception {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(SyntheticPaintings.small().colour(), png);
        Path chain = dir.resolve("chain.xml");
        Files.writeString(chain, "<chain version=\"1\"><strokes><filter name=\"Sharpen\"/></strokes></chain>");
        assertThat(Main.run("build", png.toString(), "--chain", chain.toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.toString(StandardCharsets.UTF_8).lines().toList()).hasSize(1)
                .first().asString().contains(chain.toString()).contains("unknown filter 'Sharpen'");
        assertThat(Main.run("build", png.toString(), "--bits", "12")).isEqualTo(Main.USAGE);
        assertThat(Main.run("build", png.toString(), "--threads", "0")).isEqualTo(Main.USAGE);
        assertThat(Main.run("build", png.toString(), "--normal-y", "sideways")).isEqualTo(Main.USAGE);
        assertThat(Main.run("build", png.toString(), "--chain", "fancy")).isEqualTo(Main.BAD_INPUT);
    }
}
