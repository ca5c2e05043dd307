package org.treps.kiosk;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import org.treps.cli.Main;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.stream.Stream;

/**
 * A real {@code treps kiosk SAMPLE --replay R --loop --locked} process (org.treps.cli.Main in a child JVM, as
 * ./treps starts it) in a folder of its own: temp folder, state folder (the log), status file and a copy of the
 * "moving" replay that tests can take away. Waits are on its log, its status file or the process.
 */
final class KioskProcess implements AutoCloseable {
    static final Path SAMPLE = Path.of("samples/coffee-strokes").toAbsolutePath();
    static final String PYTHON = "/usr/bin/python3";
    final Path dir, frames, tmp, state, status;
    final Process process;

    record LogLine(int index, Instant time, String text) {}

    private KioskProcess(Path dir, Process process) {
        this.dir = dir;
        this.frames = dir.resolve("frames");
        this.tmp = dir.resolve("tmp");
        this.state = dir.resolve("state");
        this.status = dir.resolve("status/kiosk.json");
        this.process = process;
    }

    static KioskProcess start(Path dir, String... jvmOptions) throws IOException {
        return start(dir, SAMPLE, jvmOptions);
    }

    /**
     * A kiosk on {@code sample}, started in {@code dir} as its working folder, with HotSpot's crash report pointed at
     * the state folder as ./treps does (a crash anywhere leaves an hs_err file under {@code dir}).
     */
    static KioskProcess start(Path dir, Path sample, String... jvmOptions) throws IOException {
        return start(dir, sample, Path.of("src/test/resources/track/moving"), List.of(), jvmOptions);
    }

    /** As above, with {@code kioskOptions} after the kiosk's usual ones (e.g. --render-scale auto). */
    static KioskProcess start(Path dir, Path sample, List<String> kioskOptions, String... jvmOptions) throws IOException {
        return start(dir, sample, Path.of("src/test/resources/track/moving"), kioskOptions, jvmOptions);
    }

    /** As above, replaying a copy of {@code replay}'s PNG frames, with {@code kioskOptions} after the usual ones. */
    static KioskProcess start(Path dir, Path sample, Path replay, List<String> kioskOptions, String... jvmOptions) throws IOException {
        Path frames = Files.createDirectories(dir.resolve("frames"));
        try (Stream<Path> files = Files.list(replay)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".png") || p.getFileName().toString().equals("timestamps.csv")).toList())
                Files.copy(f, frames.resolve(f.getFileName()));
        }
        return launch(dir, sample, List.of("--replay", frames.toString(), "--loop", "--locked",
                "--settings", dir.resolve("no-camera.properties").toString()), kioskOptions, jvmOptions);
    }

    /**
     * A kiosk fusing several cameras' replays ({@code replays}, PNG or JPEG frames, read where they are) with the rig
     * of {@code rigFile}, looped and locked, with {@code kioskOptions} after the usual ones.
     */
    static KioskProcess startFused(Path dir, Path rigFile, List<Path> replays, List<String> kioskOptions) throws IOException {
        List<String> tracking = new ArrayList<>();
        for (Path r : replays) tracking.addAll(List.of("--replay", r.toString()));
        tracking.addAll(List.of("--loop", "--locked", "--settings", rigFile.toString()));
        return launch(dir, SAMPLE, tracking, kioskOptions);
    }

    private static KioskProcess launch(Path dir, Path sample, List<String> tracking, List<String> kioskOptions, String... jvmOptions) throws IOException {
        Path tmp = Files.createDirectories(dir.resolve("tmp"));
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx512m"));
        cmd.add("-XX:ErrorFile=" + dir.resolve("state").resolve("hs_err_pid%p.log"));
        cmd.addAll(List.of(jvmOptions));
        cmd.addAll(List.of("-Djava.io.tmpdir=" + tmp, "-Dtreps.state.dir=" + dir.resolve("state"),
                "-Dtreps.config.dir=" + dir.resolve("config"), "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "kiosk", sample.toString(), "--status-file", dir.resolve("status/kiosk.json").toString(),
                "--status-every", "1"));
        cmd.addAll(tracking);
        cmd.addAll(kioskOptions);
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true).redirectOutput(dir.resolve("kiosk-output.txt").toFile());
        // what ./treps sets for a kiosk
        pb.environment().put("OPENCV_LOG_LEVEL", "ERROR");
        pb.environment().put("MALLOC_ARENA_MAX", "2");
        return new KioskProcess(dir, pb.start());
    }

    Path log() { return state.resolve("kiosk.log"); }

    /** The first log line after the first {@code after} lines that contains {@code fragment}, waiting up to {@code seconds}. */
    LogLine awaitLog(String fragment, int after, double seconds) throws IOException, InterruptedException {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (true) {
            List<String> lines = Files.exists(log()) ? Files.readAllLines(log(), StandardCharsets.UTF_8) : List.of();
            for (int i = after; i < lines.size(); i++)
                if (lines.get(i).contains(fragment)) return new LogLine(i, Instant.parse(lines.get(i).substring(0, lines.get(i).indexOf(' '))), lines.get(i));
            if (!process.isAlive() || System.nanoTime() > end)
                throw new AssertionError("no log line with \"" + fragment + "\" within " + seconds + " s (kiosk "
                        + (process.isAlive() ? "running" : "exited " + process.exitValue()) + "); log:\n" + String.join("\n", lines)
                        + "\noutput:\n" + Files.readString(dir.resolve("kiosk-output.txt")));
            Thread.sleep(20);
        }
    }

    /** The status file once it satisfies {@code ok}, as one sorted line read through python's json module (a monitor's view). */
    String awaitStatus(Predicate<String> ok, double seconds) throws IOException, InterruptedException {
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

    static String run(String... cmd) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).as("%s finished", cmd[0]).isTrue();
        assertThat(p.exitValue()).as("%s: %s", String.join(" ", cmd), out).isZero();
        return out.trim();
    }

    /** A top-level field of the sorted one-line JSON, without quotes. */
    static String field(String json, String name) {
        int at = json.indexOf("\"" + name + "\": ");
        assertThat(at).as("field %s in %s", name, json).isNotNegative();
        int start = at + name.length() + 4, end = start;
        if (json.charAt(start) == '"') end = json.indexOf('"', ++start);
        else while (end < json.length() && ",}".indexOf(json.charAt(end)) < 0) end++;
        return json.substring(start, end);
    }

    @Override public void close() {
        if (process.isAlive()) process.destroyForcibly();
    }
}
