package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;

/** {@code treps render} end to end: PNGs in, OSMesa, PNG out. */
class RenderCommandTest {
    @TempDir Path dir;
    private Path colourFile, normalFile;
    private RgbaImage colour;
    private NormalMap normals;

    @BeforeEach void writeMaps() throws IOException {
        colour = TestSurfaces.painting(48, 32, 5);
        normals = TestSurfaces.bumpy(48, 32, 6);
        Path[] files = TestSurfaces.writePngs(dir, colour, normals);
        colourFile = files[0];
        normalFile = files[1];
    }

    @Test void rendersTheMapsLikeTheReference() throws IOException {
        Path out = dir.resolve("lit.png");
        int code = Main.run("render", "--colour", colourFile.toString(), "--normal", normalFile.toString(), "--shader", "blinn-phong",
                "--light", "0.2,0.3,0.5", "--light-colour", "#ffcc88", "--light", "0.9,0.9,0.4", "--out", out.toString());
        assertThat(code).isEqualTo(Main.OK);
        RgbaImage actual = org.treps.io.ImageFiles.read(out);
        Lighting l = Lighting.defaults().withLights(java.util.List.of(new Light(0.2, 0.3, 0.5, 1, 0xcc / 255.0, 0x88 / 255.0),
                new Light(0.9, 0.9, 0.4, 1, 0xcc / 255.0, 0x88 / 255.0)));
        // the PNG round trip of the normals is exact, so the same tolerance as the renderer's own test holds
        RgbaImage expected = ReferenceRenderer.render(colour, org.treps.io.maps.NormalMapFiles.read(normalFile, colour.width(), colour.height(), org.treps.model.YAxis.UP), Shading.BLINN_PHONG, l);
        assertThat(OffscreenRendererTest.TOLERANCE.compare("cli-render", expected, actual)).isNull();
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder("colour.png", "normal.png", "lit.png");
        }
    }

    @Test void sizeOptionSetsTheOutputSize() {
        Path out = dir.resolve("big.png");
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--normal", normalFile.toString(), "--size", "100x50",
                "--out", out.toString())).isEqualTo(Main.OK);
        RgbaImage actual = org.treps.io.ImageFiles.read(out);
        assertThat(actual.width()).isEqualTo(100);
        assertThat(actual.height()).isEqualTo(50);
    }

    @Test void refusesToOverwriteAnInput() throws IOException {
        byte[] before = Files.readAllBytes(colourFile);
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--normal", normalFile.toString(), "--out", colourFile.toString()))
                .isEqualTo(Main.BAD_INPUT);
        assertThat(Files.readAllBytes(colourFile)).isEqualTo(before);
    }

    @Test void badValuesAreBadInput() throws IOException {
        Path out = dir.resolve("x.png");
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--normal", normalFile.toString(), "--light", "1,2", "--out", out.toString()))
                .isEqualTo(Main.BAD_INPUT);
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--normal", normalFile.toString(), "--shader", "toon", "--out", out.toString()))
                .isEqualTo(Main.BAD_INPUT);
        Path small = dir.resolve("small.png");
        ImageIO.write(new BufferedImage(4, 4, BufferedImage.TYPE_INT_RGB), "png", small.toFile());
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--normal", small.toString(), "--out", out.toString()))
                .isEqualTo(Main.BAD_INPUT);
        Path text = dir.resolve("notes.png");
        Files.writeString(text, "not an image");
        assertThat(Main.run("render", "--colour", text.toString(), "--normal", normalFile.toString(), "--out", out.toString()))
                .isEqualTo(Main.BAD_INPUT);
        assertThat(out).doesNotExist();
    }

    @Test void missingMapsAreAUsageError() {
        assertThat(Main.run("render", "--colour", colourFile.toString(), "--out", dir.resolve("y.png").toString())).isEqualTo(Main.USAGE);
    }

    @Test void aFolderThatIsNotAPaintingIsBadInput() {
        assertThat(Main.run("render", dir.toString(), "--out", dir.resolve("y.png").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(dir.resolve("y.png")).doesNotExist();
    }
}
