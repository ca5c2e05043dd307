package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;

/** {@code treps demo} and {@code treps render PAINTING} on the bundled samples, as the README runs them. */
class DemoCommandTest {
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

    @Test void demo_builds_exports_and_renders_the_bundled_sample() {
        int code = Main.run("demo", "--no-view", "--out", dir.toString());

        assertThat(code).as(err.toString(StandardCharsets.UTF_8)).isZero();
        String printed = out.toString(StandardCharsets.UTF_8);
        assertThat(printed).contains("astronaut-strokes").contains("strokes:").contains("total (wall)");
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
        int code = Main.run("render", "samples/chelsea-strokes", "--shader", "blinn-phong", "--light", "0.2,0.2,0.5", "--out", target.toString());

        assertThat(code).as(err.toString(StandardCharsets.UTF_8)).isZero();
        RgbaImage lit = ImageFiles.read(target);
        assertThat(lit.width()).isEqualTo(320);
        assertThat(distinctValues(lit)).isGreaterThan(100);
    }

    @Test void demo_names_a_missing_painting_in_one_line_and_exits_3() {
        int code = Main.run("demo", "--no-view", "--out", dir.toString(), "--painting", dir.resolve("nowhere").toString());

        assertThat(code).isEqualTo(Main.BAD_INPUT);
        String message = err.toString(StandardCharsets.UTF_8).strip();
        assertThat(message).contains("nowhere").doesNotContain("\n").doesNotContain("Exception");
    }

    private static long distinctValues(RgbaImage img) {
        return java.util.Arrays.stream(img.pixels()).distinct().count();
    }
}
