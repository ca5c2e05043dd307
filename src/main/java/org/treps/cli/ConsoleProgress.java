package org.treps.cli;

import java.io.PrintStream;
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
        this(label, System.err, System.console() != null);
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
