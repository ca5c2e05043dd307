package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.logging.Level;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.RotatingLogFile;

/** The GUI's log keeps the kiosk's scheme: the same line format, rotated at the same size into numbered files. */
class UiLogTest {
    @TempDir Path dir;

    @AfterEach void back() {
        System.clearProperty(UiSettings.DIR_PROPERTY);
    }

    @Test void the_gui_log_rotates_like_the_kiosks_and_keeps_the_trace() throws Exception {
        System.setProperty(UiSettings.DIR_PROPERTY, dir.toString());
        Path log = UiLog.path();
        assertThat(log).isEqualTo(dir.resolve("treps.log"));
        String filler = "x".repeat(100);
        long lines = RotatingLogFile.LIMIT_BYTES / 100 + 200;   // past one file's limit
        for (long i = 0; i < lines; i++) UiLog.get().info(String.format("line %06d %s", i, filler));
        UiLog.get().log(Level.WARNING, "failed while building", new IllegalStateException("deep down"));
        assertThat(dir.resolve("treps.log.1")).exists();
        assertThat(Files.size(dir.resolve("treps.log.1"))).isLessThanOrEqualTo(RotatingLogFile.LIMIT_BYTES);
        List<String> newest = Files.readAllLines(log);
        assertThat(newest).anyMatch(l -> l.matches("\\d{4}-\\d\\d-\\d\\dT.*Z WARNING failed while building"));
        assertThat(newest).anyMatch(l -> l.contains("IllegalStateException: deep down"));
        assertThat(Files.readAllLines(dir.resolve("treps.log.1")).get(0)).matches("\\d{4}-\\d\\d-\\d\\dT.*Z INFO line 000000 x+");
        // the old scheme wiped its one file when full: the first line now survives in .1
    }
}
