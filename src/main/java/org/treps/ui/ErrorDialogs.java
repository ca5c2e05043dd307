package org.treps.ui;

import java.awt.Component;
import java.util.logging.Level;
import javax.swing.JOptionPane;
import org.treps.model.BadInputException;

/**
 * Shows failures in plain words with what to do next; the stack trace goes to the log only.
 * A {@link BadInputException} already says which file and what is wrong, so its message is shown as is.
 */
final class ErrorDialogs {
    static final String TITLE = "TRePS could not do that";

    private ErrorDialogs() {}

    /** The one line a person reads for {@code t} while doing {@code doing} ("opening a painting"). */
    static String plainMessage(String doing, Throwable t) {
        BadInputException bad = badInput(t);
        if (bad != null) return "Problem while " + doing + ":\n" + bad.getMessage() + "\n\nCheck the file, or choose another one.";
        if (t instanceof OutOfMemoryError)
            return "Not enough memory while " + doing + ".\nClose other tabs, or start TRePS with a larger -Xmx.";
        return "Something went wrong inside TRePS while " + doing + ".\nThe details are in the log file:\n"
                + UiLog.path() + "\nPlease include it when you report the problem.";
    }

    /** Logs {@code t} and shows the dialog; returns the message shown (the status bar repeats it). */
    static String show(Component parent, String doing, Throwable t) {
        UiLog.get().log(Level.WARNING, "failed while " + doing, t);
        String message = plainMessage(doing, t);
        JOptionPane.showMessageDialog(parent, message, TITLE, JOptionPane.ERROR_MESSAGE);
        return message;
    }

    /** For a refusal that is not an exception (a wrong choice in a dialog). */
    static void refuse(Component parent, String message) {
        UiLog.get().info(message);
        JOptionPane.showMessageDialog(parent, message, TITLE, JOptionPane.ERROR_MESSAGE);
    }

    static BadInputException badInput(Throwable t) {
        for (Throwable c = t; c != null; c = c.getCause())
            if (c instanceof BadInputException b) return b;
        return null;
    }
}
