package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** --quiet and --verbose, on every command. */
class QuietVerboseTest {
    @TempDir Path out;

    @Test void every_command_takes_both() {
        for (String name : Main.COMMANDS) {
            if (name.equals("help")) continue;
            Cli help = Cli.run(name, "--help");
            assertThat(help.out()).as(name).contains("--quiet").contains("--verbose");
        }
    }

    @Test void quiet_prints_nothing_and_keeps_the_exit_code() {
        Cli loud = Cli.run("info", "samples/chelsea-strokes");
        assertThat(loud.out()).isNotBlank();
        Cli quiet = Cli.run("info", "samples/chelsea-strokes", "--quiet");
        assertThat(quiet.code()).isEqualTo(Main.OK);
        assertThat(quiet.out()).isEmpty();
        assertThat(quiet.err()).isEmpty();
        Cli built = Cli.run("build", "samples/chelsea-strokes", "--quiet", "--height", out.resolve("h.png").toString());
        assertThat(built.code()).isEqualTo(Main.OK);
        assertThat(built.out() + built.err()).isEmpty();
        assertThat(out.resolve("h.png")).exists();
        // errors still say what is wrong
        Cli bad = Cli.run("info", out.resolve("absent").toString(), "--quiet");
        assertThat(bad.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(bad.err()).startsWith("treps: ");
    }

    @Test void verbose_says_what_ran_where() {
        Cli v = Cli.run("--verbose", "info", "samples/chelsea-strokes");
        assertThat(v.code()).isEqualTo(Main.OK);
        assertThat(v.out()).isEqualTo(Cli.run("info", "samples/chelsea-strokes").out());
        assertThat(v.err()).contains("TRePS ").contains("on Java " + System.getProperty("java.version")).contains("heap up to")
                .contains("working folder").contains("info took");
        // and the next run is not verbose
        assertThat(Cli.run("info", "samples/chelsea-strokes").err()).isEmpty();
    }

    @Test void both_at_once_is_a_usage_error() {
        Cli both = Cli.run("info", "samples/chelsea-strokes", "--quiet", "--verbose");
        assertThat(both.code()).isEqualTo(Main.USAGE);
        assertThat(both.err()).contains("--quiet and --verbose contradict each other");
    }
}
