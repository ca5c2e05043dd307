package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;
import static org.treps.kiosk.KioskProcess.PYTHON;
import static org.treps.kiosk.KioskProcess.field;
import static org.treps.kiosk.KioskProcess.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.Optional;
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
 * The real kiosk process ({@code treps kiosk SAMPLE --replay R --loop --locked}: org.treps.cli.Main in a child
 * JVM, as ./treps starts it) on its own temp folder, poked as a visitor or the gallery would: Escape, a window
 * close request (WM_DELETE_WINDOW, as a window manager's close button sends), a mouse click, its camera frames
 * taken away and given back, the exit chord, SIGTERM. Every wait is on the kiosk's log, its status file or the
 * process itself. Needs xdotool and python3-xlib (./treps test installs both).
 */
class KioskProcessTest {
    @TempDir Path dir;
    private KioskProcess k;

    @BeforeEach void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
    }

    @AfterEach void tearDown() {
        if (k != null) k.close();
    }

    private static Optional<String> leftovers(Path folder) throws IOException {
        try (Stream<Path> all = Files.walk(folder)) {
            return all.filter(p -> !p.equals(folder)).map(folder::relativize).map(Path::toString).reduce((a, b) -> a + ", " + b);
        }
    }

    @Test void lockedItIgnoresEscapeCloseAndClicksHealsAVanishedCameraAndExitsZeroOnTheChord() throws Exception {
        k = KioskProcess.start(dir);
        k.awaitLog("head tracking is on: frames from replay", 0, 120);
        LogLine on = k.awaitLog("window open: ", 0, 60);

        run("xdotool", "key", "Escape");
        k.awaitLog("locked: ignored Escape", on.index(), 30);
        assertThat(run(PYTHON, "src/test/resources/kiosk/close-window.py", "TRePS kiosk")).isEqualTo("1");
        k.awaitLog("locked: ignored a window close request", on.index(), 30);
        run("xdotool", "click", "1");
        LogLine click = k.awaitLog("locked: ignored a mouse button", on.index(), 30);
        // still running: it goes on rewriting its status after all three
        k.awaitStatus(s -> s.contains("\"state\": \"running\"") && Instant.parse(field(s, "updated")).isAfter(click.time()), 30);
        assertThat(k.process.isAlive()).isTrue();

        // the camera goes away: within a second the light sweeps, and the screen keeps being drawn
        Path away = dir.resolve("unplugged");
        Instant gone = Instant.now();
        Files.move(k.frames, away);
        LogLine off = k.awaitLog("head tracking is off, the light sweeps slowly by itself.", on.index(), 30);
        assertThat(Duration.between(gone, off.time()).toMillis()).as("ms until the sweep").isLessThan(1000);
        String during = k.awaitStatus(s -> s.contains("\"motion\": \"sweep\""), 30);
        long framesThen = Long.parseLong(field(during, "frames"));
        k.awaitStatus(s -> s.contains("\"motion\": \"sweep\"") && Long.parseLong(field(s, "frames")) > framesThen + 2, 30);

        // ...and back: tracking resumes within 5 s, with no restart of the program
        Instant back = Instant.now();
        Files.move(away, k.frames);
        LogLine again = k.awaitLog("head tracking is on: frames from replay", off.index(), 30);
        assertThat(again.text()).contains("again after");
        assertThat(Duration.between(back, again.time()).toMillis()).as("ms until tracking resumes").isLessThan(5000);
        k.awaitStatus(s -> s.contains("\"motion\": \"head\"") && s.contains("\"tracking\": true"), 30);

        run("xdotool", "key", "ctrl+alt+q");
        assertThat(k.process.waitFor(30, TimeUnit.SECONDS)).as("exited on the chord").isTrue();
        assertThat(k.process.exitValue()).isZero();
        k.awaitLog("kiosk stopped: exit chord ctrl+alt+Q", again.index(), 5);
        assertThat(k.awaitStatus(s -> s.contains("\"state\": \"stopped\""), 5)).contains("\"tracking\": false");
        assertThat(leftovers(k.tmp)).as("left in the temp folder").isEmpty();
    }

    @Test void sigtermExitsZeroWithinTwoSecondsAndLeavesNoTempFiles() throws Exception {
        k = KioskProcess.start(dir);
        k.awaitLog("head tracking is on", 0, 120);
        LogLine on = k.awaitLog("window open: ", 0, 60);
        k.awaitStatus(s -> s.contains("\"tracking\": true") && Instant.parse(field(s, "updated")).isAfter(on.time()), 30);
        long sent = System.nanoTime();
        k.process.destroy();   // SIGTERM on Linux
        assertThat(k.process.waitFor(10, TimeUnit.SECONDS)).isTrue();
        double seconds = (System.nanoTime() - sent) / 1e9;
        assertThat(k.process.exitValue()).as("exit code").isZero();
        assertThat(seconds).as("seconds from SIGTERM to exit").isLessThan(2.0);
        k.awaitLog("kiosk stopped: SIGTERM", on.index(), 5);
        assertThat(leftovers(k.tmp)).as("left in the temp folder").isEmpty();
        assertThat(leftovers(k.status.getParent())).as("next to the status file").contains("kiosk.json");
        assertThat(leftovers(k.state)).as("next to the log").contains("kiosk.log");
    }

    @Test void sigtermDuringTheSurfaceBuildStillExitsZero() throws Exception {
        k = KioskProcess.start(dir, Path.of("samples/astronaut-strokes").toAbsolutePath());
        // the stroke filters' threads exist only while the surface is being built, after the handler went in
        long end = System.nanoTime() + 120_000_000_000L;
        while (!threadNamed(k.process.pid(), "treps-stroke-fi")) {
            assertThat(k.process.isAlive()).as("kiosk alive while it builds").isTrue();
            assertThat(System.nanoTime()).as("the build's threads appeared").isLessThan(end);
            Thread.sleep(5);
        }
        k.process.destroy();   // SIGTERM
        assertThat(k.process.waitFor(10, TimeUnit.SECONDS)).isTrue();
        assertThat(k.process.exitValue()).as("exit code of a SIGTERM during the build").isZero();
    }

    /** Whether the process has a thread whose (15-character) OS name is {@code name}. */
    private static boolean threadNamed(long pid, String name) throws IOException {
        try (Stream<Path> tasks = Files.list(Path.of("/proc", Long.toString(pid), "task"))) {
            for (Path t : tasks.toList()) {
                try {
                    if (Files.readString(t.resolve("comm")).trim().equals(name)) return true;
                } catch (IOException gone) {
                    // the thread ended while we looked
                }
            }
        } catch (java.nio.file.NoSuchFileException exited) {
            return false;
        }
        return false;
    }
}
