package org.treps.io;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.function.Consumer;
import java.util.logging.Handler;
import java.util.logging.LogRecord;

/**
 * The one log scheme of TRePS (the kiosk's log and the GUI's): one line per event, "2026-12-24T03:04:05.678Z LEVEL
 * text", a stack trace under its line, rotated like logrotate: past {@link #LIMIT_BYTES} the file becomes NAME.1
 * (older ones shift to .2 ... .{@value #OLD_FILES}, the oldest is dropped) and a fresh file starts, so a program
 * that runs for months holds at most 5 MB of log and the newest lines are always under the plain name.
 */
public final class RotatingLogFile implements AutoCloseable {
    public static final long LIMIT_BYTES = 1 << 20;
    public static final int OLD_FILES = 4;
    private static final DateTimeFormatter TIME = DateTimeFormatter.ISO_INSTANT.withZone(ZoneOffset.UTC);
    private static final long ROTATION_RETRY_NANOS = 60_000_000_000L;

    private final Path path;
    private final long limit;
    private final Consumer<String> complaints;
    private Writer out;
    private long size;
    private long nextRotationTry = Long.MIN_VALUE;

    private RotatingLogFile(Path path, long limit, Consumer<String> complaints) {
        this.path = path;
        this.limit = limit;
        this.complaints = complaints;
    }

    /**
     * Opens (appends to) the log at {@code path}, creating its folder.
     * @param complaints hears, in one line, a rotation or a write that failed (the log itself cannot say so)
     */
    public static RotatingLogFile open(Path path, long limitBytes, Consumer<String> complaints) throws IOException {
        RotatingLogFile log = new RotatingLogFile(path.toAbsolutePath(), limitBytes, complaints);
        Files.createDirectories(log.path.getParent());
        log.reopen();
        return log;
    }

    /** The file that holds the newest lines. */
    public Path path() { return path; }

    /** {@code NAME.N}: the Nth older file. */
    public Path generation(int n) { return path.resolveSibling(path.getFileName() + "." + n); }

    /** Appends one line (and the cause's stack trace); a failure goes to the complaints, never to the caller. */
    public synchronized void write(String level, String line, Throwable cause) {
        if (out == null) return;   // closed
        StringBuilder b = new StringBuilder().append(TIME.format(Instant.now())).append(' ').append(level).append(' ')
                .append(line).append('\n');
        if (cause != null) {
            StringWriter trace = new StringWriter();
            cause.printStackTrace(new PrintWriter(trace));
            b.append(trace);
        }
        byte[] bytes = b.toString().getBytes(StandardCharsets.UTF_8);
        if (size > 0 && size + bytes.length > limit && System.nanoTime() >= nextRotationTry) {
            try {
                rotate();
            } catch (IOException e) {
                // the line still goes to the file, which grows past its limit until a rotation succeeds (tried again a
                // minute later, not on every line)
                nextRotationTry = System.nanoTime() + ROTATION_RETRY_NANOS;
                complaints.accept("cannot rotate the log " + path + " (" + e + ")");
            }
        }
        try {
            out.write(b.toString());
            out.flush();
            size += bytes.length;
        } catch (IOException e) {
            // a full disk must not take the program down
            complaints.accept("cannot write the log " + path + " (" + e.getMessage() + ")");
        }
    }

    /**
     * Shifts the generations and starts a fresh file. Whatever fails on the way (a full disk, a read-only old file),
     * the log is open again afterwards, appending to the plain name: a rotation that failed once used to leave the
     * writer closed, and every later line of the run was lost.
     */
    private void rotate() throws IOException {
        out.close();
        try {
            Files.deleteIfExists(generation(OLD_FILES));
            for (int g = OLD_FILES - 1; g >= 1; g--)
                if (Files.exists(generation(g))) Files.move(generation(g), generation(g + 1), StandardCopyOption.REPLACE_EXISTING);
            Files.move(path, generation(1), StandardCopyOption.REPLACE_EXISTING);
        } finally {
            reopen();
        }
    }

    private void reopen() throws IOException {
        out = Files.newBufferedWriter(path, StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
        size = Files.size(path);
    }

    /** A java.util.logging handler writing into this file, with the same line format and rotation. */
    public Handler handler() {
        return new Handler() {
            @Override public void publish(LogRecord r) {
                if (!isLoggable(r)) return;
                String text = r.getMessage();
                if (r.getParameters() != null && r.getParameters().length > 0) text = java.text.MessageFormat.format(text, r.getParameters());
                write(r.getLevel().getName(), text, r.getThrown());
            }
            @Override public void flush() {}   // every line is flushed as it is written
            @Override public void close() { RotatingLogFile.this.close(); }
        };
    }

    @Override public synchronized void close() {
        if (out == null) return;
        try {
            out.close();
        } catch (IOException ignored) {
            // nothing more to say: the program is exiting
        }
        out = null;
    }
}
