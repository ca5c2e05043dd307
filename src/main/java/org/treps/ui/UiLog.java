package org.treps.ui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.logging.Logger;
import org.treps.io.RotatingLogFile;

/**
 * The GUI's log file: where stack traces go, so dialogs can stay in plain language. The About box
 * shows its path.
 */
final class UiLog {
    private static final Logger LOG = Logger.getLogger("org.treps.ui");
    private static Path path;

    private UiLog() {}

    static synchronized Logger get() {
        ensureOpen();
        return LOG;
    }

    /** Where the log is written (created on first use). */
    static synchronized Path path() {
        ensureOpen();
        return path;
    }

    /** Opens the log in the settings folder, again when that folder changed (tests point it elsewhere). */
    private static void ensureOpen() {
        Path dir = UiSettings.configDir();
        if (path != null && path.getParent().equals(dir)) return;
        for (java.util.logging.Handler h : LOG.getHandlers()) {
            LOG.removeHandler(h);
            h.close();
        }
        open(dir);
    }

    private static void open(Path dir) {
        path = dir.resolve("treps.log");
        // --verbose: the lines also reach the "org.treps" logger's stderr handler
        LOG.setUseParentHandlers(Boolean.getBoolean("treps.verbose"));
        try {
            // the kiosk's scheme (RotatingLogFile): 1 MB files, four older ones kept, so a long session cannot fill the disk
            LOG.addHandler(RotatingLogFile.open(path, RotatingLogFile.LIMIT_BYTES, System.err::println).handler());
        } catch (IOException | SecurityException e) {
            // no log file: fall back to stderr rather than losing the details
            LOG.setUseParentHandlers(true);
        }
    }
}
