package org.treps.cli;

import java.io.PrintWriter;
import java.io.Writer;
import java.util.logging.ConsoleHandler;
import java.util.logging.Level;
import java.util.logging.Logger;
import org.treps.io.AppFolder;
import org.treps.model.TrepsVersion;
import picocli.CommandLine;

/**
 * --quiet and --verbose, which every command takes. Quiet: nothing on standard output and no progress bar, only
 * errors on standard error and the exit code (like {@code grep -q}: {@code treps info --check --quiet P} is a
 * silent check). Verbose: TRePS's log lines (the GUI's and the kiosk's included) also go to standard error, down to
 * the detail level, with the version, runtime, heap and folders of the run first.
 */
final class Verbosity {
    /** Whether progress bars stay hidden (read by {@link ConsoleProgress}); set for the length of one run. */
    static volatile boolean quiet;
    static final Logger LOG = Logger.getLogger("org.treps");

    private Verbosity() {}

    /** Applies the options to the command line about to run; a usage error when both are given. */
    static void apply(boolean isQuiet, boolean isVerbose, CommandLine cl) {
        if (isQuiet && isVerbose) throw new CommandLine.ParameterException(cl, "--quiet and --verbose contradict each other: give one");
        quiet = isQuiet;
        if (isQuiet) cl.setOut(new PrintWriter(Writer.nullWriter()));
        if (isVerbose) {
            System.setProperty("treps.verbose", "true");
            ConsoleHandler toStderr = new ConsoleHandler();
            toStderr.setLevel(Level.FINE);
            toStderr.setFormatter(new java.util.logging.Formatter() {
                @Override public String format(java.util.logging.LogRecord r) {
                    String trace = "";
                    if (r.getThrown() != null) {
                        java.io.StringWriter w = new java.io.StringWriter();
                        r.getThrown().printStackTrace(new PrintWriter(w));
                        trace = w.toString();
                    }
                    return "treps: " + r.getLevel().getName().toLowerCase(java.util.Locale.ROOT) + ": " + formatMessage(r) + System.lineSeparator() + trace;
                }
            });
            LOG.setLevel(Level.FINE);
            LOG.addHandler(toStderr);
            Runtime rt = Runtime.getRuntime();
            LOG.fine(TrepsVersion.line() + " on Java " + System.getProperty("java.version") + " (" + System.getProperty("java.home")
                    + "), heap up to " + rt.maxMemory() / (1 << 20) + " MB, " + rt.availableProcessors() + " cores");
            LOG.fine("working folder " + System.getProperty("user.dir") + "; application folder "
                    + (AppFolder.jarFolder() == null ? "(classes, not a jar)" : AppFolder.jarFolder()));
        }
    }

    /** Back to the defaults after a run (tests run many commands in one JVM). */
    static void reset() {
        quiet = false;
        System.clearProperty("treps.verbose");
        for (var h : LOG.getHandlers()) {
            LOG.removeHandler(h);
            h.close();
        }
        LOG.setLevel(null);
    }
}
