package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/** {@code treps demo} and {@code treps render PAINTING} on the bundled samples, as the README runs them. */
class DemoCommandTest {
    @TempDir Path dir;

    @Test void demo_builds_exports_and_renders_the_bundled_sample() {
        Cli r = Cli.run("demo", "--no-view", "--out", dir.toString());

        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.out()).contains("astronaut-strokes").contains("strokes:").contains("total (wall)");
        // every step the demo runs is timed, so a newcomer sees where the time goes
        assertThat(r.out()).contains("steps:").containsPattern("read painting +[0-9.]+ s").containsPattern("build +[0-9.]+ s")
                .containsPattern("write maps +[0-9.]+ s").containsPattern("render \\(OSMesa\\) +[0-9.]+ s");
        RgbaImage height = ImageFiles.read(dir.resolve("astronaut-strokes_height.png"));
        RgbaImage normal = ImageFiles.read(dir.resolve("astronaut-strokes_normal_gl.png"));
        RgbaImage lit = ImageFiles.read(dir.resolve("astronaut-strokes_phong.png"));
        for (RgbaImage img : new RgbaImage[] {height, normal, lit}) {
            assertThat(img.width()).isEqualTo(1024);
            assertThat(img.height()).isEqualTo(768);
            assertThat(distinctValues(img)).as("a built surface is not flat").isGreaterThan(100);
        }
    }

    @Test void render_builds_a_painting_given_by_path() {
        Path target = dir.resolve("chelsea.png");
        Cli r = Cli.run("render", "samples/chelsea-strokes", "--shader", "blinn-phong", "--light", "0.2,0.2,0.5", "--out", target.toString());

        assertThat(r.code()).as(r.toString()).isZero();
        RgbaImage lit = ImageFiles.read(target);
        assertThat(lit.width()).isEqualTo(320);
        assertThat(distinctValues(lit)).isGreaterThan(100);
    }

    @Test void demo_names_a_missing_painting_in_one_line_and_exits_3() {
        Cli r = Cli.run("demo", "--no-view", "--out", dir.toString(), "--painting", dir.resolve("nowhere").toString());

        assertThat(r.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains("nowhere").doesNotContain("Exception");
    }

    private static long distinctValues(RgbaImage img) {
        return Arrays.stream(img.pixels()).distinct().count();
    }
}
