package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;

/**
 * The progress bar follows stderr, where it is drawn, not stdin and stdout (what System.console() asks about): a
 * build run in a real terminal (util-linux {@code script} gives the child JVM a pseudo-terminal) with {@code 2> log}
 * leaves no bar in the log, and with {@code > out} still draws it on the terminal. Without the launcher's property,
 * so the JVM's own look at its fd 2 is what is tested.
 */
class StderrProgressTest {
    private static final Path SCRIPT = Path.of("/usr/bin/script");

    @Test void stderr_to_a_file_gets_no_bar_though_stdout_is_a_terminal(@TempDir Path dir) throws Exception {
        Path log = dir.resolve("log");
        String terminal = inTerminal(dir, "2> " + quoted(log.toString()));
        assertThat(Files.readString(log)).as("the redirected stderr").doesNotContain("\r").doesNotContain("[#");
        assertThat(terminal).contains("normal map:");   // stdout, on the terminal: the build ran
    }

    @Test void stdout_to_a_file_leaves_the_bar_on_the_terminal(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("out");
        String terminal = inTerminal(dir, "> " + quoted(out.toString()));
        assertThat(terminal).as("stderr, on the terminal").contains("\rbuild astronaut-strokes [").contains("/5200");
        assertThat(Files.readString(out)).contains("normal map:").doesNotContain("\r");
    }

    /** What the terminal showed while a build of the sample ran in it with {@code redirect}. */
    private static String inTerminal(Path dir, String redirect) throws Exception {
        assumeTrue(Files.isExecutable(SCRIPT), "util-linux script is needed for a pseudo-terminal");
        List<String> java = ChildJvm.start(512, Main.class.getName(), "build", Path.of("samples", "astronaut-strokes").toAbsolutePath().toString(),
                "--height", dir.resolve("h.png").toString(), "--normal", dir.resolve("n.png").toString()).command();
        String line = java.stream().map(StderrProgressTest::quoted).collect(Collectors.joining(" ")) + " " + redirect;
        Process p = new ProcessBuilder(SCRIPT.toString(), "-qec", line, "/dev/null")
                .redirectInput(ProcessBuilder.Redirect.from(new java.io.File("/dev/null"))).redirectErrorStream(true).start();
        String shown = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(2, TimeUnit.MINUTES)).isTrue();
        assertThat(p.exitValue()).as(shown).isZero();
        return shown;
    }

    private static String quoted(String s) { return "'" + s.replace("'", "'\\''") + "'"; }
}
