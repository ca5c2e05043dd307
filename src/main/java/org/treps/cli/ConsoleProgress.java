package org.treps.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.model.Progress;

/** A one-line progress bar on stderr, drawn only when a person is watching a terminal. */
final class ConsoleProgress implements Progress, AutoCloseable {
    private static final int WIDTH = 30;
    private final String label;
    private final PrintStream out;
    private final boolean enabled;
    private final long started = System.nanoTime();
    private long lastDraw;
    private boolean drawn;

    ConsoleProgress(String label) {
        this(label, System.err, STDERR_IS_TERMINAL && !Verbosity.quiet);
    }

    /** Whether stderr, where the bar is drawn, is a terminal; asked once (an exec of the JVM does not change it). */
    static final boolean STDERR_IS_TERMINAL = stderrIsTerminal();

    /**
     * Asks about stderr itself: {@code System.console()} answers for stdin and stdout, so {@code 2> log} filled the log
     * with carriage-return lines and {@code > out} hid the bar. Java 17 cannot ask isatty(2): the launcher's
     * {@code [ -t 2 ]} comes as {@code -Dtreps.stderr.tty}; without it, Linux names fd 2's file under /proc; elsewhere
     * System.console() is the best guess left.
     */
    private static boolean stderrIsTerminal() {
        String told = System.getProperty("treps.stderr.tty");
        if (told != null) return Boolean.parseBoolean(told);
        Path fd2 = Path.of("/proc/self/fd/2");
        try {
            return isTerminalDevice(Files.readSymbolicLink(fd2).toString());
        } catch (IOException | UnsupportedOperationException | SecurityException e) {
            return System.console() != null;
        }
    }

    /** Whether a file descriptor's link target under /proc names a terminal (not a file, "pipe:[...]" or "socket:[...]"). */
    static boolean isTerminalDevice(String target) {
        return target.startsWith("/dev/pts/") || target.matches("/dev/(tty[0-9]*|ttyS[0-9]+|console)");
    }

    ConsoleProgress(String label, PrintStream out, boolean enabled) {
        this.label = label;
        this.out = out;
        this.enabled = enabled;
    }

    @Override public synchronized void update(long done, long total) {
        if (!enabled) return;
        long now = System.nanoTime();
        if (drawn && now - lastDraw < 100_000_000L && done < total) return;
        lastDraw = now;
        drawn = true;
        StringBuilder line = new StringBuilder("\r").append(label).append(' ');
        if (total > 0) {
            int filled = (int) Math.min(WIDTH, WIDTH * done / total);
            line.append('[').append("#".repeat(filled)).append(" ".repeat(WIDTH - filled)).append("] ");
            line.append(done).append('/').append(total);
            double elapsed = (now - started) / 1e9;
            if (done > 0 && done < total) line.append(String.format("  eta %.0fs", elapsed * (total - done) / done));
        } else {
            line.append(done);
        }
        out.print(line);
        out.flush();
    }

    @Override public synchronized void close() {
        if (enabled && drawn) {
            out.print("\r" + " ".repeat(label.length() + WIDTH + 40) + "\r");
            out.flush();
        }
    }
}
