package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.treps.kiosk.KioskProcess.PYTHON;
import static org.treps.kiosk.KioskProcess.field;
import static org.treps.kiosk.KioskProcess.run;

import java.io.IOException;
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
 * Issue 21's crash sequence, again and again: a locked kiosk on the large sample with a looped replay gets Escape
 * and a window close request (both ignored), runs on for a while, and is then ended by the exit chord or SIGTERM
 * in turn. Every round must exit 0 and leave no HotSpot crash report: the llvmpipe SIGSEGV and the SIGABRT from
 * J3D-Renderer-1 both came at or after an exit that did not stop Java 3D first, and both left hs_err files. The run
 * after the close request is long enough (15 s here, 3 min in the heavy profile) for a consequence that comes late,
 * and it is watched the whole time: the process must stay alive and its status must show frames being drawn.
 * Twenty rounds in the heavy profile ({@code mvn verify -Pheavy}), two in {@code ./treps test}.
 */
class KioskCrashLoopTest {
    private static final boolean HEAVY = Boolean.getBoolean("treps.test.heavy");
    private static final int ROUNDS = HEAVY ? 20 : 2;
    private static final double RUN_SECONDS = HEAVY ? 180 : 15;
    private static final Path LARGE_SAMPLE = Path.of("samples/astronaut-strokes").toAbsolutePath();

    @TempDir Path dir;
    private KioskProcess k;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
    }

    @AfterEach void tearDown() {
        if (k != null) k.close();
    }

    @Test void everyRoundOfEscapeCloseRequestLongRunAndExitEndsWithCodeZeroAndNoCrashReport() throws Exception {
        for (int round = 0; round < ROUNDS; round++) {
            boolean bySignal = round % 2 == 1;
            Path roundDir = Files.createDirectories(dir.resolve("round-" + round));
            k = KioskProcess.start(roundDir, LARGE_SAMPLE);
            LogLine open = k.awaitLog("window open: ", 0, 180);
            k.awaitLog("a JVM crash report would go to " + roundDir.resolve("state"), 0, 5);

            run("xdotool", "key", "Escape");
            k.awaitLog("locked: ignored Escape", open.index(), 30);
            assertThat(run(PYTHON, "src/test/resources/kiosk/close-window.py", "TRePS kiosk")).isEqualTo("1");
            LogLine closeAsked = k.awaitLog("locked: ignored a window close request", open.index(), 30);

            watchItRun(closeAsked.time(), RUN_SECONDS, round);

            if (bySignal) k.process.destroy();   // SIGTERM on Linux
            else run("xdotool", "key", "ctrl+alt+q");
            assertThat(k.process.waitFor(30, TimeUnit.SECONDS)).as("round %d exited", round).isTrue();
            assertThat(k.process.exitValue()).as("round %d (%s): exit code; output:%n%s", round, bySignal ? "SIGTERM" : "chord",
                    Files.readString(roundDir.resolve("kiosk-output.txt"))).isZero();
            k.awaitLog(bySignal ? "kiosk stopped: SIGTERM" : "kiosk stopped: exit chord", closeAsked.index(), 5);
            assertThat(crashReports(roundDir)).as("round %d: HotSpot crash reports", round).isEmpty();
            assertThat(crashReports(Path.of("").toAbsolutePath())).as("crash reports in the test's working folder").isEmpty();
        }
    }

    /** Waits {@code seconds} past {@code from}, checking every status update that the kiosk lives and draws. */
    private void watchItRun(Instant from, double seconds, int round) throws IOException, InterruptedException {
        Instant end = from.plusMillis((long) (seconds * 1000));
        long frames = -1;
        while (Instant.now().isBefore(end)) {
            Instant asked = Instant.now();
            String s = k.awaitStatus(st -> Instant.parse(field(st, "updated")).isAfter(asked), 30);
            assertThat(k.process.isAlive()).as("round %d: alive %s after the close request", round, java.time.Duration.between(from, Instant.now())).isTrue();
            long now = Long.parseLong(field(s, "frames"));
            assertThat(now).as("round %d: frames drawn keep rising", round).isGreaterThanOrEqualTo(frames);
            frames = now;
        }
        assertThat(frames).as("round %d: frames drawn by the end", round).isPositive();
    }

    private static List<Path> crashReports(Path folder) throws IOException {
        try (Stream<Path> all = Files.walk(folder, 4)) {
            return all.filter(p -> p.getFileName().toString().startsWith("hs_err_pid")).toList();
        }
    }
}
