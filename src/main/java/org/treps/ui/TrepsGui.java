package org.treps.ui;

import java.awt.GraphicsEnvironment;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.logging.Level;
import javax.swing.SwingUtilities;

/** Starts the designer GUI; the CLI's {@code treps gui} and {@code treps} with no command call this. */
public final class TrepsGui {
    private TrepsGui() {}

    /** Whether a screen is there to show a window on. */
    public static boolean displayAvailable() {
        return !GraphicsEnvironment.isHeadless();
    }

    /**
     * Opens the main window (with {@code painting} in the first tab when not null) and returns when
     * the designer has closed it.
     */
    public static void runUntilClosed(Path painting) throws InterruptedException {
        CountDownLatch closed = new CountDownLatch(1);
        try {
            SwingUtilities.invokeAndWait(() -> {
                MainWindow w = open(painting);
                w.addWindowListener(new WindowAdapter() {
                    @Override public void windowClosed(WindowEvent e) { closed.countDown(); }
                });
            });
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("the main window could not be created", e.getCause());
        }
        closed.await();
    }

    /** Creates and shows the main window on the event thread; tests use this directly. */
    static MainWindow open(Path painting) {
        UiSettings settings = UiSettings.load();
        LookAndFeelChoice laf = LookAndFeelChoice.parse(settings.get("laf", null), LookAndFeelChoice.FLAT_LIGHT);
        try {
            laf.apply();
        } catch (ReflectiveOperationException | javax.swing.UnsupportedLookAndFeelException | RuntimeException e) {
            UiLog.get().log(Level.WARNING, "look and feel " + laf + " unavailable, using the default", e);
        }
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> UiLog.get().log(Level.SEVERE, "uncaught on " + t.getName(), e));
        MainWindow w = new MainWindow(settings);
        w.setVisible(true);
        w.newTab();
        // a file from the command line or the desktop's "Open with" opens as a drop of it would (a chain, an LP file...)
        if (painting != null) ((FileDrop) w.getTransferHandler()).open(painting);
        else if (Preferences.reopenTabs(settings)) for (Path p : Preferences.lastSession(settings)) w.openPainting(p);
        return w;
    }
}
