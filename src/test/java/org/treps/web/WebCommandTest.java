package org.treps.web;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;
import org.treps.compose.relief.ReliefDepth;
import org.treps.io.ImageFiles;
import org.treps.io.PngEncoder;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.YAxis;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;

/** {@code treps web}: the folder it writes, and the folders it refuses. */
class WebCommandTest {
    static final String SAMPLE = "samples/chelsea-strokes";

    @TempDir Path dir;

    @Test void writesTheFlatFolderWithItsMarker() throws Exception {
        Path out = dir.resolve("page");
        Cli r = Cli.run("web", SAMPLE, "--out", out.toString(), "--light", "0.2,0.3,0.5", "--shader", "blinn-phong", "--title", "Chelsea <cat>");
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.out()).contains("wrote " + out).contains("index.html");
        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactlyInAnyOrderElementsOf(WebExport.FILES);
        }
        assertThat(Files.readString(out.resolve("index.html"))).contains("<title>Chelsea &lt;cat&gt;</title>").contains("<canvas id=\"treps\"");
        String scene = Files.readString(out.resolve("scene.js"));
        assertThat(scene).contains("\"shader\": \"blinn-phong\"").contains("\"x\": 0.2");
    }

    @Test void replacesAnEarlierExportAndKeepsAFileBesideIt() throws Exception {
        Path out = dir.resolve("page");
        assertThat(Cli.run("web", SAMPLE, "--out", out.toString()).code()).isZero();
        Files.writeString(out.resolve("notes.txt"), "mine");
        Cli again = Cli.run("web", SAMPLE, "--out", out.toString(), "--mode", "raking");
        assertThat(again.code()).as(again.toString()).isZero();
        assertThat(Files.readString(out.resolve("scene.js"))).contains("\"kind\": \"raking\"");
        assertThat(Files.readString(out.resolve("notes.txt"))).isEqualTo("mine");
    }

    @Test void refusesAFolderThatIsNotAnEarlierExport() throws Exception {
        Path out = Files.createDirectories(dir.resolve("someone-elses"));
        Files.writeString(out.resolve("index.html"), "their page");
        Cli r = Cli.run("web", SAMPLE, "--out", out.toString());
        assertThat(r.code()).isEqualTo(3);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains(out.toString()).contains("is not a page treps web wrote");
        assertThat(Files.readString(out.resolve("index.html"))).isEqualTo("their page");
        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.count()).isEqualTo(1);
        }
    }

    @Test void neverWritesIntoThePaintingsOwnFolder() throws Exception {
        Path painting = dir.resolve("chelsea");
        Files.createDirectories(painting);
        try (Stream<Path> files = Files.list(Path.of(SAMPLE))) {
            for (Path f : files.toList()) Files.copy(f, painting.resolve(f.getFileName()));
        }
        List<String> before;
        try (Stream<Path> files = Files.list(painting)) { before = files.map(Path::toString).sorted().toList(); }
        Cli r = Cli.run("web", painting.toString(), "--out", painting.toString());
        assertThat(r.code()).as(r.toString()).isEqualTo(3);
        assertThat(r.errLines()).hasSize(1);
        try (Stream<Path> files = Files.list(painting)) { assertThat(files.map(Path::toString).sorted().toList()).isEqualTo(before); }
    }

    @Test void aLargeCanvasFromMapFilesIsThePageOfTheMapsReadWhole() throws Exception {
        int w = 2100, h = 40;
        Path colour = dir.resolve("c.png"), normal = dir.resolve("n.png"), height = dir.resolve("h.png"), out = dir.resolve("page");
        WebTilesTest.writeMaps(w, h, colour, normal, height, true);
        Cli r = Cli.run("web", "--colour", colour.toString(), "--normal", normal.toString(), "--height", height.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.err()).contains("cut into 2 full-resolution tiles");
        Path whole = dir.resolve("whole");
        WebExport.write(whole, new WebScene("c.png", ImageFiles.read(colour), NormalMapFiles.read(normal, w, h, YAxis.UP),
                ReliefMaps.bake(HeightMapFiles.read(height, w, h), ReliefDepth.DEFAULT_PX), Shading.PHONG, Lighting.defaults(), Relief.DEFAULT));
        for (String f : List.of("maps.js", "preview.js")) assertThat(Files.readString(out.resolve(f))).as(f).isEqualTo(Files.readString(whole.resolve(f)));
        WebTilesTest.assertSameFolders(whole.resolve(WebExport.TILES), out.resolve(WebExport.TILES));
    }

    @Test void aLargeCanvasWithANoiseNormalMapIsRefusedInOneLine() throws Exception {
        int w = 2100, h = 8;
        Path colour = dir.resolve("c.png"), normal = dir.resolve("noise.png"), out = dir.resolve("page");
        WebTilesTest.writeMaps(w, h, colour, normal, null, false);
        byte[] rgb = new byte[3 * w * h];
        new java.util.Random(4).nextBytes(rgb);
        ImageFiles.writePng(new PngEncoder.Pixels(w, h, 3, 1, rgb), java.util.Map.of(), normal);
        Cli r = Cli.run("web", "--colour", colour.toString(), "--normal", normal.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.toString()).isEqualTo(3);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains(normal.toString()).contains("not a normal map");
        assertThat(out).doesNotExist();
    }

    @Test void refusesAModelThePageDoesNotDraw() {
        Cli r = Cli.run("web", SAMPLE, "--out", dir.resolve("p").toString(), "--shader", "gouraud");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("phong, blinn-phong or cook-torrance");
        assertThat(dir.resolve("p")).doesNotExist();
    }
}
