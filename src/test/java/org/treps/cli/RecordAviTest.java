package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code treps record --format avi} refuses what it must before it touches a file (the writing itself: AviRecordingTest). */
class RecordAviTest {
    @TempDir Path dir;
    private final PrintStream saved = System.err;
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    @BeforeEach void capture() { System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8)); }

    @AfterEach void restore() { System.setErr(saved); }

    private String[] files() throws Exception {
        try (Stream<Path> list = Files.list(dir)) {
            return list.map(p -> p.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    @Test void noCameraLeavesNoFile() throws Exception {
        assertThat(Main.run("record", "--camera", "97", "--format", "avi", "--out", dir.resolve("s.avi").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.toString()).startsWith("treps: No camera found at index 97");
        assertThat(files()).isEmpty();
    }

    @Test void refusesAnExistingRecordingAndANameThatIsNotAvi() throws Exception {
        Path old = Files.writeString(dir.resolve("old.avi"), "an earlier recording");
        assertThat(Main.run("record", "--camera", "97", "--format", "avi", "--out", old.toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.toString()).contains("old.avi: already exists");
        assertThat(old).hasContent("an earlier recording");
        assertThat(Main.run("record", "--camera", "97", "--format", "avi", "--out", dir.resolve("s.mp4").toString())).isEqualTo(Main.BAD_INPUT);
        assertThat(err.toString()).contains("s.mp4: an MJPEG recording needs a name ending in .avi");
        assertThat(files()).containsExactly("old.avi");
    }
}
