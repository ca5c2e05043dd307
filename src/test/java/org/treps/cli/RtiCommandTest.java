package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code treps rti} from the command line: what it writes, what it prints, how it refuses. */
class RtiCommandTest {
    private static final String SAMPLE = "samples/chelsea-strokes";

    @TempDir Path dir;

    @Test void writesAPtmNamedAfterThePaintingAndPrintsThePsnr() {
        Path out = dir.resolve("new/folder");
        Cli r = Cli.run("rti", SAMPLE, "--out", out.toString(), "--lights", "12");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        assertThat(out.resolve("chelsea-strokes.ptm")).isRegularFile();
        assertThat(r.out()).contains("wrote ").containsPattern("held-out light .*: PSNR \\d+\\.\\d dB");
    }

    @Test void writesARelightFolder() {
        Cli r = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--format", "relight", "--type", "hsh", "--lights", "16");
        assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
        assertThat(dir.resolve("info.json")).isRegularFile();
        for (int j = 0; j < 9; j++) assertThat(dir.resolve("plane_" + j + ".jpg")).isRegularFile();
    }

    /**
     * treps rti's images are exactly what `treps render --shader phong --specular 0 --ambient 0 --diffuse 1 --shadows off --occlusion off --light-dir`
     * draws on the GPU, in linear light too (`--linear-light on`, render's and rti's default for a capture).
     */
    @Test void rtiImagesAreWhatRenderDrawsWithALightDirection() {
        org.treps.model.RgbaImage colour = org.treps.io.ImageFiles.read(Path.of(SAMPLE, "painting.png"));
        var painting = org.treps.io.PaintingFiles.open(Path.of(SAMPLE));
        var normals = org.treps.compose.SurfaceBuilder.build(painting, org.treps.io.chain.ChainPresets.load("standard"),
                org.treps.compose.BuildOptions.defaults()).normalMap();
        org.treps.rti.DiffuseImages exact = new org.treps.rti.DiffuseImages(painting.colour(), normals);
        org.treps.rti.DiffuseImages linear = new org.treps.rti.DiffuseImages(painting.colour(), normals, true);
        for (String dir : new String[] {"0,0,1", "-0.6,0.5,0.4", "0.3,-0.8,0.5", "linear 0.3,-0.8,0.5"}) {
            boolean on = dir.startsWith("linear ");
            String d = dir.substring(on ? "linear ".length() : 0);
            Path out = this.dir.resolve("lit-" + dir.replace(',', '_').replace(' ', '_') + ".png");
            Cli r = Cli.run("render", SAMPLE, "--shader", "phong", "--specular", "0", "--ambient", "0", "--diffuse", "1",
                    "--shadows", "off", "--occlusion", "off", "--light-dir", d, "--linear-light", on ? "on" : "off", "--out", out.toString());
            assertThat(r.code()).as(r.toString()).isEqualTo(Main.OK);
            String[] p = d.split(",");
            var expected = (on ? linear : exact).image(org.treps.render.Light.towards(Double.parseDouble(p[0]), Double.parseDouble(p[1]), Double.parseDouble(p[2])));
            var actual = org.treps.io.ImageFiles.read(out);
            int worst = 0;
            for (int i = 0; i < expected.pixels().length; i++)
                for (int s = 0; s <= 16; s += 8) worst = Math.max(worst, Math.abs((expected.pixels()[i] >> s & 0xff) - (actual.pixels()[i] >> s & 0xff)));
            assertThat(worst).as("worst channel difference, light %s", dir).isLessThanOrEqualTo(1);
        }
        assertThat(colour.width()).isEqualTo(320);
    }

    @Test void usageErrorsExitTwo() {
        Cli few = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--lights", "5");
        assertThat(few.code()).isEqualTo(Main.USAGE);
        assertThat(few.err()).contains("--lights 5: need at least 6");
        Cli hshInPtm = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--type", "hsh");
        assertThat(hshInPtm.code()).isEqualTo(Main.USAGE);
        assertThat(hshInPtm.err()).contains("--format relight");
    }

    @Test void badValuesExitThreeWithOneLine() throws Exception {
        Cli format = Cli.run("rti", SAMPLE, "--out", dir.toString(), "--format", "tiff");
        assertThat(format.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(format.errLines()).containsExactly("treps: --format 'tiff': use ptm or relight");
        Path file = Files.writeString(dir.resolve("taken.txt"), "keep");
        Cli notAFolder = Cli.run("rti", SAMPLE, "--out", file.toString());
        assertThat(notAFolder.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(notAFolder.errLines()).hasSize(1);
        assertThat(Files.readString(file)).isEqualTo("keep");
        Cli linear = Cli.run("rti", SAMPLE, "--out", dir.resolve("linear").toString(), "--linear-light", "yes");
        assertThat(linear.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(linear.errLines()).containsExactly("treps: --linear-light 'yes': must be on or off");
        assertThat(dir.resolve("linear")).doesNotExist();
    }
}
