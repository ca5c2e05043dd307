package org.treps.model;

import java.nio.file.Path;

/**
 * A user-supplied file or value that TRePS cannot use. The message is one line a person can act on:
 * it names the file (and line, where known) and what is wrong. The CLI maps it to exit code 3 and the
 * GUI to an error dialog; neither shows a stack trace.
 */
public class BadInputException extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final Path file;
    private final int line;

    public BadInputException(Path file, int line, String problem) {
        super(format(file, line, problem));
        this.file = file;
        this.line = line;
    }

    public BadInputException(Path file, String problem) {
        this(file, -1, problem);
    }

    public BadInputException(Path file, int line, String problem, Throwable cause) {
        super(format(file, line, problem), cause);
        this.file = file;
        this.line = line;
    }

    public BadInputException(Path file, String problem, Throwable cause) {
        this(file, -1, problem, cause);
    }

    /** For bad values that do not come from a file (a command-line option, a GUI field). */
    public BadInputException(String problem) {
        super(problem);
        this.file = null;
        this.line = -1;
    }

    /** The offending file, or null when the bad input was not a file. */
    public Path file() {
        return file;
    }

    /** 1-based line number in {@link #file()}, or -1 when unknown. */
    public int line() {
        return line;
    }

    private static String format(Path file, int line, String problem) {
        String where = file == null ? "" : file.toString();
        if (line > 0) where += ":" + line;
        return where.isEmpty() ? problem : where + ": " + problem;
    }
}
