package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/** What counts as a terminal behind /proc/self/fd/2, and a bar that is off draws nothing. */
class ConsoleProgressTest {
    @Test void terminals_are_told_from_files_pipes_and_sockets() {
        for (String t : new String[] {"/dev/pts/0", "/dev/pts/17", "/dev/tty", "/dev/tty3", "/dev/ttyS0", "/dev/console"})
            assertThat(ConsoleProgress.isTerminalDevice(t)).as(t).isTrue();
        for (String t : new String[] {"pipe:[81234]", "socket:[99]", "/tmp/log", "/dev/null", "/home/x/dev/pts/1", "/tmp/log (deleted)"})
            assertThat(ConsoleProgress.isTerminalDevice(t)).as(t).isFalse();
    }

    @Test void a_bar_that_is_off_prints_nothing_and_one_that_is_on_draws_and_clears() {
        ByteArrayOutputStream off = new ByteArrayOutputStream(), on = new ByteArrayOutputStream();
        try (ConsoleProgress p = new ConsoleProgress("x", new PrintStream(off, true, StandardCharsets.UTF_8), false)) {
            p.update(1, 2);
        }
        try (ConsoleProgress p = new ConsoleProgress("x", new PrintStream(on, true, StandardCharsets.UTF_8), true)) {
            p.update(1, 2);
        }
        assertThat(off.size()).isZero();
        assertThat(on.toString(StandardCharsets.UTF_8)).startsWith("\rx [###############               ] 1/2").endsWith("\r");
    }
}
