package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/** {@code treps build --colour}: the composited image is written (and read back by ImageIO), bad choices are usage errors. */
class ColourOptionTest {
    private static final String SAMPLE = "samples/coffee-strokes";

    @Test void buildWritesTheKubelkaMunkColourImageAndNothingElse(@TempDir Path dir) {
        Path out = dir.resolve("km.png");
        Cli r = Cli.run("build", SAMPLE, "--colour", out.toString(), "--colour-mix", "km", "--ground", "#F0E8D8");
        assertThat(r.code()).as(r.toString()).isZero();
        RgbaImage img = ImageFiles.read(out);
        assertThat(img.width()).isEqualTo(320);
        assertThat(img.height()).isEqualTo(240);
        assertThat(r.out()).contains("colour image: " + out + " (km over #F0E8D8)").contains("colour km");
        assertThat(dir.toFile().list()).containsExactly("km.png");
    }

    @Test void alphaAndKmDiffer(@TempDir Path dir) {
        Path a = dir.resolve("a.png"), k = dir.resolve("k.png");
        assertThat(Cli.run("build", SAMPLE, "--colour", a.toString(), "--colour-mix", "alpha").code()).isZero();
        assertThat(Cli.run("build", SAMPLE, "--colour", k.toString()).code()).isZero();
        assertThat(ImageFiles.read(a)).isNotEqualTo(ImageFiles.read(k));
    }

    @Test void badChoicesAreUsageErrors(@TempDir Path dir) {
        String out = dir.resolve("c.png").toString();
        Cli mix = Cli.run("build", SAMPLE, "--colour", out, "--colour-mix", "rgb");
        assertThat(mix.code()).isEqualTo(2);
        assertThat(mix.err()).contains("--colour-mix must be alpha or km, was rgb");
        Cli ground = Cli.run("build", SAMPLE, "--colour", out, "--ground", "beige");
        assertThat(ground.code()).isEqualTo(2);
        assertThat(ground.err()).contains("--ground must be a colour #RRGGBB, was beige");
        Cli alone = Cli.run("build", SAMPLE, "--colour-mix", "km");
        assertThat(alone.code()).isEqualTo(2);
        assertThat(alone.err()).contains("need --colour OUT.png");
        Cli jpeg = Cli.run("build", SAMPLE, "--colour", dir.resolve("c.jpg").toString());
        assertThat(jpeg.code()).isEqualTo(2);
        assertThat(Files.exists(dir.resolve("c.png"))).isFalse();
    }

    @Test void renderLightsTheCompositedColour(@TempDir Path dir) {
        Path plain = dir.resolve("plain.png"), km = dir.resolve("km.png");
        String[] common = {"render", SAMPLE, "--shader", "flat", "--size", "160x120"};
        Cli a = Cli.run(concat(common, "--out", plain.toString()));
        assertThat(a.code()).as(a.toString()).isZero();
        Cli b = Cli.run(concat(common, "--out", km.toString(), "--colour-mix", "km"));
        assertThat(b.code()).as(b.toString()).isZero();
        assertThat(ImageFiles.read(km)).isNotEqualTo(ImageFiles.read(plain));
    }

    private static String[] concat(String[] a, String... b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }
}
