package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;

/** {@code treps paint} through {@link Main#run}, as a user calls it: options, exit codes, what it refuses. */
class PaintCommandTest {
    @TempDir Path dir;
    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();
    private PrintStream savedOut;
    private PrintStream savedErr;
    private Path photo;

    @BeforeEach void setUp() {
        savedOut = System.out;
        savedErr = System.err;
        System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
        photo = dir.resolve("photo.png");
        ImageFiles.writePng(TestPhotos.photo("coffee.jpg", 96), photo);
    }

    @AfterEach void restore() {
        System.setOut(savedOut);
        System.setErr(savedErr);
    }

    private String stderr() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test void paintsAFolderWithTheRequestedOptions() {
        Path target = dir.resolve("painted");
        int code = Main.run("paint", photo.toString(), target.toString(), "--strokes", "120", "--seed", "9",
                "--style", "expressionist", "--width", "64");
        assertThat(code).as(stderr()).isEqualTo(Main.OK);
        var painting = PaintingFiles.open(target);
        assertThat(painting.width()).isEqualTo(64);
        assertThat(painting.height()).isEqualTo(48);
        assertThat(painting.strokeCount()).isBetween(116, 120);
        assertThat(out.toString(StandardCharsets.UTF_8)).contains(painting.strokeCount() + " strokes");
    }

    @Test void replacesAnEarlierPaintingAndDropsItsSurplusAtlasPages() throws IOException {
        Path target = dir.resolve("painted");
        assertThat(Main.run("paint", photo.toString(), target.toString(), "--strokes", "50")).isEqualTo(Main.OK);
        // an earlier, bigger painting in the same folder had a second page the new one does not name
        Files.write(target.resolve("strokes-1.png"), Files.readAllBytes(target.resolve("strokes-0.png")));
        assertThat(Main.run("paint", photo.toString(), target.toString(), "--strokes", "80")).as(stderr()).isEqualTo(Main.OK);
        assertThat(target.resolve("strokes-1.png")).doesNotExist();
        assertThat(PaintingFiles.open(target).strokeCount()).isBetween(77, 80);
        // the new painting was made in a scratch folder beside the old one, which is gone again
        try (var files = Files.list(dir)) {
            assertThat(files.map(f -> f.getFileName().toString())).containsExactlyInAnyOrder("photo.png", "painted");
        }
        try (var files = Files.list(target)) {
            assertThat(files.map(f -> f.getFileName().toString())).containsExactlyInAnyOrder("painting.xml", "painting.png", "strokes-0.png");
        }
    }

    @Test void refusesAFolderHoldingSomethingElse() throws IOException {
        Path target = Files.createDirectories(dir.resolve("holiday"));
        Path keep = Files.writeString(target.resolve("notes.txt"), "mine");
        assertThat(Main.run("paint", photo.toString(), target.toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(stderr()).contains("holiday").contains("not empty");
        try (var files = Files.list(target)) {
            assertThat(files).containsExactly(keep);
        }
    }

    @Test void neverWritesOverThePhoto() throws IOException {
        Path target = dir.resolve("painted");
        assertThat(Main.run("paint", photo.toString(), target.toString(), "--strokes", "40")).isEqualTo(Main.OK);
        Path inside = target.resolve("painting.png");
        byte[] before = Files.readAllBytes(inside);
        assertThat(Main.run("paint", inside.toString(), target.toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(stderr()).contains("overwritten");
        assertThat(Files.readAllBytes(inside)).isEqualTo(before);
    }

    @Test void badOptionsAndInputsGiveOneLineErrors() {
        assertThat(Main.run("paint", photo.toString(), dir.resolve("a").toString(), "--style", "cubist")).isEqualTo(Main.BAD_INPUT);
        assertThat(stderr()).contains("cubist").contains("impressionist");
        assertThat(Main.run("paint", photo.toString(), dir.resolve("b").toString(), "--strokes", "0")).isEqualTo(Main.BAD_INPUT);
        assertThat(Main.run("paint", dir.resolve("missing.png").toString(), dir.resolve("c").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(stderr()).contains("missing.png");
        assertThat(Main.run("paint", photo.toString())).isEqualTo(Main.USAGE);
        assertThat(stderr().lines().filter(l -> l.startsWith("treps:")).count()).isEqualTo(3);
        assertThat(dir.resolve("a")).doesNotExist();
        assertThat(dir.resolve("c")).doesNotExist();
    }
}
