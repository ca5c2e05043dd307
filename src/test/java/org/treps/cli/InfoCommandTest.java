package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.model.ControlPoint;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/** {@code treps info} through {@link Main#run}, as a user would call it. */
class InfoCommandTest {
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

    @Test void printsSizeStrokeCountsPagesAndLayers() {
        Path folder = dir.resolve("sample");
        List<RgbaImage> pages = List.of(new RgbaImage(32, 32), new RgbaImage(16, 16));
        StrokeImageSource images = StrokeImageSource.inMemory(pages);
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 40, 30)) {
            w.colourImage(new RgbaImage(40, 30));
            w.atlasPage(0, pages.get(0));
            w.atlasPage(1, pages.get(1));
            w.stroke(new SimpleStroke(new Placement(0, 0, 1, 1, 8, 8, 0, 0, 0, 0), images));
            w.stroke(new SimpleStroke(new Placement(1, 1, 1, 1, 8, 8, 1, 0, 0, 1), images));
            w.stroke(new SmoothStroke(new Placement(5, 2, 1, 1, 8, 8, 0, 8, 8, 2), images, 0x102030, 4,
                    List.of(new ControlPoint(1, 2, 0.5))));
            w.stroke(new SimpleStroke(new Placement(9, 3, 1, 1, 8, 8, 0, 8, 0, 7), images));
        }

        int code = Main.run("info", folder.toString());

        assertThat(code).isEqualTo(Main.OK);
        assertThat(err.toString(StandardCharsets.UTF_8)).isEmpty();
        assertThat(out.toString(StandardCharsets.UTF_8).lines()).containsSubsequence(
                "width:       40", "height:      30", "strokes:     4", "simple:      3", "smooth:      1",
                "atlas pages: 2", "layers:      4 (0-2, 7)");
    }

    @Test void aPlainImageHasNoStrokes() {
        Path png = dir.resolve("photo.png");
        ImageFiles.writePng(new RgbaImage(5, 3), png);
        assertThat(Main.run("info", png.toString())).isEqualTo(Main.OK);
        assertThat(out.toString(StandardCharsets.UTF_8).lines())
                .contains("width:       5", "height:      3", "strokes:     0", "layers:      none");
    }

    @Test void aBadFileExitsWithThreeAndOneLineOnStderr() throws Exception {
        Path folder = Files.createDirectories(dir.resolve("broken"));
        Files.writeString(folder.resolve("painting.xml"), "<painting version=\"1\" width=\"8\" height=\"6\" image=\"painting.png\">\n<stroke id=\"1\"");

        int code = Main.run("info", folder.toString());

        assertThat(code).isEqualTo(Main.BAD_INPUT);
        List<String> lines = err.toString(StandardCharsets.UTF_8).lines().toList();
        assertThat(lines).hasSize(1);
        assertThat(lines.get(0)).startsWith("treps: " + folder.resolve("painting.xml") + ":");
        assertThat(out.toString(StandardCharsets.UTF_8)).isEmpty();
    }

    @Test void aMissingArgumentIsAUsageError() {
        assertThat(Main.run("info")).isEqualTo(Main.USAGE);
    }

    @Test void layerRangesAreCompact() {
        assertThat(PaintingSummary.ranges(new TreeSet<>(List.of(0, 1, 2, 3, 7, 9, 10)))).isEqualTo("0-3, 7, 9, 10");
        assertThat(PaintingSummary.ranges(new TreeSet<>(List.of(4)))).isEqualTo("4");
    }

}
