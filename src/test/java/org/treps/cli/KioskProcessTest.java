package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.render.viewer.Canvases;

/**
 * The real kiosk process ({@code treps kiosk SAMPLE --replay R --loop --locked}: org.treps.cli.Main in a child
 * JVM, as ./treps starts it) on its own temp folder, poked as a visitor or the gallery would: Escape, a window
 * close request (WM_DELETE_WINDOW, as a window manager's close button sends), a mouse click, its camera frames
 * taken away and given back, the exit chord, SIGTERM. Every wait is on the kiosk's log, its status file or the
 * process itself. Needs xdotool and python3-xlib (./treps test installs both).
 */
class KioskProcessTest {
    private static final Path SAMPLE = Path.of("samples/coffee-strokes").toAbsolutePath();
    private static final String PYTHON = "/usr/bin/python3";
    @TempDir Path dir;
    private Path frames, tmp, state, status;
    private Process kiosk;

    @BeforeEach void setUp() throws IOException {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "the kiosk needs an X display (run under xvfb-run)");
        frames = Files.createDirectories(dir.resolve("frames"));
        Path moving = Path.of("src/test/resources/track/moving");
        try (Stream<Path> files = Files.list(moving)) {
            for (Path f : files.toList()) Files.copy(f, frames.resolve(f.getFileName()));
        }
        tmp = Files.createDirectories(dir.resolve("tmp"));
        state = dir.resolve("state");
        status = dir.resolve("status/kiosk.json");
    }

    @AfterEach void tearDown() {
        if (kiosk != null && kiosk.isAlive()) kiosk.destroyForcibly();
    }

    private void startKiosk() throws IOException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx512m", "-Djava.io.tmpdir=" + tmp, "-Dtreps.state.dir=" + state, "-Dtreps.config.dir=" + dir.resolve("config"),
                "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "kiosk", SAMPLE.toString(), "--replay", frames.toString(), "--loop", "--locked",
                "--settings", dir.resolve("no-camera.properties").toString(), "--status-file", status.toString(), "--status-every", "1"));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("kiosk-output.txt").toFile());
        pb.environment().put("OPENCV_LOG_LEVEL", "ERROR");
        kiosk = pb.start();
    }

    private Path log() { return state.resolve("kiosk.log"); }

    /** The first log line after the first {@code after} lines that contains {@code fragment}, waiting up to {@code seconds}. */
    private LogLine awaitLog(String fragment, int after, double seconds) throws Exception {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (true) {
            List<String> lines = Files.exists(log()) ? Files.readAllLines(log(), StandardCharsets.UTF_8) : List.of();
            for (int i = after; i < lines.size(); i++)
                if (lines.get(i).contains(fragment)) return new LogLine(i, Instant.parse(lines.get(i).substring(0, lines.get(i).indexOf(' '))), lines.get(i));
            if (!kiosk.isAlive() || System.nanoTime() > end)
                throw new AssertionError("no log line with \"" + fragment + "\" within " + seconds + " s (kiosk "
                        + (kiosk.isAlive() ? "running" : "exited " + kiosk.exitValue()) + "); log:\n" + String.join("\n", lines)
                        + "\noutput:\n" + Files.readString(dir.resolve("kiosk-output.txt")));
            Thread.sleep(20);
        }
    }

    record LogLine(int index, Instant time, String text) {}

    /** The status file's text once it satisfies {@code ok}, read through python's json module (a monitor's view of it). */
    private String awaitStatus(Predicate<String> ok, double seconds) throws Exception {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        String last = null;
        while (System.nanoTime() < end) {
            if (Files.exists(status)) {
                last = run(PYTHON, "-c", "import json,sys; d=json.load(open(sys.argv[1])); print(json.dumps(d, sort_keys=True))", status.toString());
                if (ok.test(last)) return last;
            }
            Thread.sleep(50);
        }
        throw new AssertionError("status never matched within " + seconds + " s; last: " + last);
    }

    private static String run(String... cmd) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).as("%s finished", cmd[0]).isTrue();
        assertThat(p.exitValue()).as("%s: %s", String.join(" ", cmd), out).isZero();
        return out.trim();
    }

    private static Optional<String> leftovers(Path folder) throws IOException {
        try (Stream<Path> all = Files.walk(folder)) {
            return all.filter(p -> !p.equals(folder)).map(folder::relativize).map(Path::toString).reduce((a, b) -> a + ", " + b);
        }
    }

    @Test void lockedItIgnoresEscapeCloseAndClicksHealsAVanishedCameraAndExitsZeroOnTheChord() throws Exception {
        startKiosk();
        awaitLog("head tracking is on: frames from replay", 0, 120);
        LogLine on = awaitLog("window open: ", 0, 60);

        run("xdotool", "key", "Escape");
        awaitLog("locked: ignored Escape", on.index(), 30);
        assertThat(run(PYTHON, "src/test/resources/kiosk/close-window.py", "TRePS kiosk")).isEqualTo("1");
        awaitLog("locked: ignored a window close request", on.index(), 30);
        run("xdotool", "click", "1");
        LogLine click = awaitLog("locked: ignored a mouse button", on.index(), 30);
        // still running: it goes on rewriting its status after all three
        awaitStatus(s -> s.contains("\"state\": \"running\"") && Instant.parse(field(s, "updated")).isAfter(click.time()), 30);
        assertThat(kiosk.isAlive()).isTrue();

        // the camera goes away: within a second the light sweeps, and the screen keeps being drawn
        Path away = dir.resolve("unplugged");
        Instant gone = Instant.now();
        Files.move(frames, away);
        LogLine off = awaitLog("head tracking is off, the light sweeps slowly by itself.", on.index(), 30);
        assertThat(Duration.between(gone, off.time()).toMillis()).as("ms until the sweep").isLessThan(1000);
        String during = awaitStatus(s -> s.contains("\"motion\": \"sweep\""), 30);
        long framesThen = Long.parseLong(field(during, "frames"));
        awaitStatus(s -> s.contains("\"motion\": \"sweep\"") && Long.parseLong(field(s, "frames")) > framesThen + 2, 30);

        // ...and back: tracking resumes within 5 s, with no restart of the program
        Instant back = Instant.now();
        Files.move(away, frames);
        LogLine again = awaitLog("head tracking is on: frames from replay", off.index(), 30);
        assertThat(again.text()).contains("again after");
        assertThat(Duration.between(back, again.time()).toMillis()).as("ms until tracking resumes").isLessThan(5000);
        awaitStatus(s -> s.contains("\"motion\": \"head\"") && s.contains("\"tracking\": true"), 30);

        run("xdotool", "key", "ctrl+alt+q");
        assertThat(kiosk.waitFor(30, TimeUnit.SECONDS)).as("exited on the chord").isTrue();
        assertThat(kiosk.exitValue()).isZero();
        awaitLog("kiosk stopped: exit chord ctrl+alt+Q", again.index(), 5);
        assertThat(awaitStatus(s -> s.contains("\"state\": \"stopped\""), 5)).contains("\"tracking\": false");
        assertThat(leftovers(tmp)).as("left in the temp folder").isEmpty();
    }

    @Test void sigtermExitsZeroWithinTwoSecondsAndLeavesNoTempFiles() throws Exception {
        startKiosk();
        awaitLog("head tracking is on", 0, 120);
        LogLine on = awaitLog("window open: ", 0, 60);
        awaitStatus(s -> s.contains("\"tracking\": true") && Instant.parse(field(s, "updated")).isAfter(on.time()), 30);
        long sent = System.nanoTime();
        kiosk.destroy();   // SIGTERM on Linux
        assertThat(kiosk.waitFor(10, TimeUnit.SECONDS)).isTrue();
        double seconds = (System.nanoTime() - sent) / 1e9;
        assertThat(kiosk.exitValue()).as("exit code").isZero();
        assertThat(seconds).as("seconds from SIGTERM to exit").isLessThan(2.0);
        awaitLog("kiosk stopped: SIGTERM", on.index(), 5);
        assertThat(leftovers(tmp)).as("left in the temp folder").isEmpty();
        assertThat(leftovers(status.getParent())).as("next to the status file").contains("kiosk.json");
        assertThat(leftovers(state)).as("next to the log").contains("kiosk.log");
    }

    /** A top-level field of the sorted one-line JSON, without quotes. */
    private static String field(String json, String name) {
        int at = json.indexOf("\"" + name + "\": ");
        assertThat(at).as("field %s in %s", name, json).isNotNegative();
        int start = at + name.length() + 4, end = start;
        boolean quoted = json.charAt(start) == '"';
        if (quoted) end = json.indexOf('"', ++start);
        else while (end < json.length() && ",}".indexOf(json.charAt(end)) < 0) end++;
        return json.substring(start, end);
    }
}
