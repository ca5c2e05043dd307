package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.treps.kiosk.KioskProcess.field;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.kiosk.KioskProcess.LogLine;
import org.treps.render.viewer.Canvases;

/**
 * The real kiosk process with {@code --render-scale auto}: its own render thread draws the frames, so SIGTERM while it
 * draws (the light sweeping, frame after frame) must still stop it before the universe goes: exit 0, no JVM crash
 * report (docs/decisions/kiosk-stops-the-renderer-first.md). The status counts frames put on the screen.
 */
class ScaledKioskProcessTest {
    @TempDir Path dir;
    private KioskProcess k;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
    }

    @AfterEach void tearDown() {
        if (k != null) k.close();
    }

    @Test void framesShownAreCountedAndSigtermDuringASweepExitsZeroWithoutACrash() throws Exception {
        k = KioskProcess.start(dir, KioskProcess.SAMPLE, List.of("--render-scale", "auto"));
        LogLine on = k.awaitLog("window open: ", 0, 120);
        assertThat(on.text()).contains("render scale auto");
        // the camera goes away: the light sweeps and the render thread draws frame after frame
        Files.move(k.frames, dir.resolve("unplugged"));
        String during = k.awaitStatus(s -> s.contains("\"motion\": \"sweep\"") && Instant.parse(field(s, "updated")).isAfter(on.time()), 30);
        long frames = Long.parseLong(field(during, "frames"));
        String later = k.awaitStatus(s -> Long.parseLong(field(s, "frames")) > frames + 5, 30);
        assertThat(Double.parseDouble(field(later, "fps"))).as("frames shown a second while sweeping").isPositive();
        long sent = System.nanoTime();
        k.process.destroy();   // SIGTERM on Linux, with frames being drawn
        assertThat(k.process.waitFor(10, TimeUnit.SECONDS)).isTrue();
        assertThat(k.process.exitValue()).as("exit code").isZero();
        assertThat((System.nanoTime() - sent) / 1e9).as("seconds from SIGTERM to exit").isLessThan(2.0);
        k.awaitLog("kiosk stopped: SIGTERM", on.index(), 5);
        try (Stream<Path> all = Files.walk(dir)) {
            assertThat(all.map(p -> p.getFileName().toString()).filter(n -> n.startsWith("hs_err"))).as("JVM crash reports").isEmpty();
        }
    }
}
