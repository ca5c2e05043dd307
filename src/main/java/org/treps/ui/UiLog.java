package org.treps.ui;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.logging.FileHandler;
import java.util.logging.Logger;
import java.util.logging.SimpleFormatter;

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
        LOG.setUseParentHandlers(false);
        try {
            Files.createDirectories(dir);
            // one file, appended, capped at 1 MB so a long kiosk run cannot fill the disk
            FileHandler handler = new FileHandler(path.toString(), 1 << 20, 1, true);
            handler.setFormatter(new SimpleFormatter());
            LOG.addHandler(handler);
        } catch (IOException | SecurityException e) {
            // no log file: fall back to stderr rather than losing the details
            LOG.setUseParentHandlers(true);
        }
    }
}
