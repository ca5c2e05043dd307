package org.treps.kiosk;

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
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.treps.model.BadInputException;

/**
 * The kiosk's log: one line per event (start, camera lost and found, frame-rate drops, errors, ignored input).
 * The file rotates like logrotate: past {@link #LIMIT_BYTES} it becomes {@code kiosk.log.1} (older ones shift to
 * .2 ... .{@value #OLD_FILES}, the oldest is dropped) and a fresh {@code kiosk.log} starts, so a kiosk that runs
 * for months holds at most 5 MB of log and the newest lines are always in the plain name. Every line also goes
 * to standard error, which systemd keeps in its journal; stack traces go to the file only.
 */
public final class KioskLog implements AutoCloseable {
    static final long LIMIT_BYTES = 1 << 20;
    static final int OLD_FILES = 4;
    private static final DateTimeFormatter TIME = DateTimeFormatter.ISO_INSTANT.withZone(ZoneOffset.UTC);

    private final Path path;
    private final PrintWriter err;
    private final long limit;
    private final Map<String, Long> lastSaid = new ConcurrentHashMap<>();
    private Writer out;
    private long size;
    private long nextRotationTry = Long.MIN_VALUE;
    private static final long ROTATION_RETRY_NANOS = 60_000_000_000L;

    private KioskLog(Path path, PrintWriter err, long limit) {
        this.path = path;
        this.err = err;
        this.limit = limit;
    }

    /** Opens (appends to) the log at {@code path}. */
    public static KioskLog open(Path path, PrintWriter err) {
        return open(path, err, LIMIT_BYTES);
    }

    static KioskLog open(Path path, PrintWriter err, long limitBytes) {
        KioskLog log = new KioskLog(path.toAbsolutePath(), err, limitBytes);
        try {
            Files.createDirectories(log.path.getParent());
            log.reopen();
        } catch (IOException e) {
            throw new BadInputException(path, "cannot open the kiosk log (" + e.getMessage() + ")", e);
        }
        return log;
    }

    /** The file that holds the newest lines. */
    Path path() { return path; }

    public void info(String line) { write("INFO", line, null); }

    void warn(String line) { write("WARNING", line, null); }

    /** An error line, with its stack trace in the file; standard error gets the line only. */
    void error(String line, Throwable cause) { write("ERROR", line, cause); }

    /** Logs {@code line} unless a line of the same {@code kind} was logged less than {@code seconds} ago. */
    void infoAtMostEvery(String kind, double seconds, String line) {
        long now = System.nanoTime();
        Long before = lastSaid.get(kind);
        if (before != null && now - before < seconds * 1e9) return;
        lastSaid.put(kind, now);
        info(line);
    }

    private synchronized void write(String level, String line, Throwable cause) {
        synchronized (err) {
            err.println("treps: " + line);
            err.flush();
        }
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
                complain("cannot rotate the kiosk log " + path + " (" + e + ")");
            }
        }
        try {
            out.write(b.toString());
            out.flush();
            size += bytes.length;
        } catch (IOException e) {
            // a full disk must not take the kiosk down; standard error still has the line
            complain("cannot write the kiosk log " + path + " (" + e.getMessage() + ")");
        }
    }

    private void complain(String line) {
        synchronized (err) {
            err.println("treps: " + line);
            err.flush();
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

    /** {@code kiosk.log.N}: the Nth older file. */
    Path generation(int n) { return path.resolveSibling(path.getFileName() + "." + n); }

    @Override public synchronized void close() {
        if (out == null) return;
        try {
            out.close();
        } catch (IOException ignored) {
            // nothing more to say: the kiosk is exiting
        }
        out = null;
    }
}
