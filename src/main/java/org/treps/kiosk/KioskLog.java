package org.treps.kiosk;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.treps.io.RotatingLogFile;
import org.treps.model.BadInputException;

/**
 * The kiosk's log: one line per event (start, camera lost and found, frame-rate drops, errors, ignored input), in
 * TRePS's one log scheme ({@link RotatingLogFile}: 1 MB files, {@code kiosk.log.1} ... {@code .4} behind the plain
 * name, the GUI's log the same). Every line also goes to standard error, which systemd keeps in its journal; stack
 * traces go to the file only.
 */
public final class KioskLog implements AutoCloseable {
    static final long LIMIT_BYTES = RotatingLogFile.LIMIT_BYTES;
    static final int OLD_FILES = RotatingLogFile.OLD_FILES;

    private final PrintWriter err;
    private final RotatingLogFile file;
    private final Map<String, Long> lastSaid = new ConcurrentHashMap<>();

    private KioskLog(RotatingLogFile file, PrintWriter err) {
        this.file = file;
        this.err = err;
    }

    /** Opens (appends to) the log at {@code path}. */
    public static KioskLog open(Path path, PrintWriter err) {
        return open(path, err, LIMIT_BYTES);
    }

    static KioskLog open(Path path, PrintWriter err, long limitBytes) {
        try {
            return new KioskLog(RotatingLogFile.open(path, limitBytes, line -> say(err, line)), err);
        } catch (IOException e) {
            throw new BadInputException(path, "cannot open the kiosk log (" + e.getMessage() + ")", e);
        }
    }

    /** The file that holds the newest lines. */
    Path path() { return file.path(); }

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

    private void write(String level, String line, Throwable cause) {
        say(err, line);
        file.write(level, line, cause);
    }

    private static void say(PrintWriter err, String line) {
        synchronized (err) {
            err.println("treps: " + line);
            err.flush();
        }
    }

    /** {@code kiosk.log.N}: the Nth older file. */
    Path generation(int n) { return file.generation(n); }

    @Override public void close() {
        file.close();
    }
}
