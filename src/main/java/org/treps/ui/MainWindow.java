package org.treps.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Rectangle;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.logging.Level;
import javax.swing.JFrame;
import javax.swing.JOptionPane;
import javax.swing.JTabbedPane;
import javax.swing.SwingWorker;
import javax.swing.WindowConstants;
import org.treps.model.Painting;

/**
 * The designer's main window: menu bar, toolbar and up to {@value #MAX_TABS} painting tabs.
 * Closing a tab or the window with unsaved chain changes asks first.
 */
final class MainWindow extends JFrame {
    static final int MAX_TABS = 10;
    private final UiSettings settings;
    private final JTabbedPane tabs = new JTabbedPane();
    private final MainActions actions;
    private final List<Runnable> tabListeners = new ArrayList<>();
    /** Tabs a painting is being read into: not empty any more, though they show nothing yet. */
    private final java.util.Set<PaintingTab> loading = new java.util.HashSet<>();

    MainWindow(UiSettings settings) {
        super("TRePS designer");
        this.settings = settings;
        setName("mainWindow");
        setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        tabs.setName("tabs");
        tabs.setTabLayoutPolicy(JTabbedPane.SCROLL_TAB_LAYOUT);
        tabs.addChangeListener(e -> fireTabChange());
        actions = new MainActions(this, settings);
        setJMenuBar(actions.menuBar());
        add(actions.toolBar(), BorderLayout.NORTH);
        add(tabs, BorderLayout.CENTER);
        // a painting, image, chain or LP file dropped anywhere on the window (components with their own drop say no)
        setTransferHandler(new FileDrop(this));
        setMinimumSize(new Dimension(800, 560));
        Rectangle bounds = settings.windowBounds();
        if (bounds != null) setBounds(bounds);
        else {
            setSize(1280, 860);
            setLocationRelativeTo(null);
        }
        if ("true".equals(settings.get("window.maximized", "false"))) setExtendedState(MAXIMIZED_BOTH);
        addWindowListener(new WindowAdapter() {
            @Override public void windowClosing(WindowEvent e) { closeWindow(); }
        });
        fireTabChange();
    }

    MainActions actions() { return actions; }

    UiSettings settings() { return settings; }

    JTabbedPane tabs() { return tabs; }

    /** The tab in front, or null when none is open. */
    PaintingTab currentTab() { return (PaintingTab) tabs.getSelectedComponent(); }

    List<PaintingTab> allTabs() {
        List<PaintingTab> all = new ArrayList<>();
        for (int i = 0; i < tabs.getTabCount(); i++) all.add((PaintingTab) tabs.getComponentAt(i));
        return all;
    }

    /** Called when the front tab changes or its content does (dirty, maps, undo state). */
    void onTabChange(Runnable r) { tabListeners.add(r); }

    private void fireTabChange() {
        for (Runnable r : List.copyOf(tabListeners)) r.run();
    }

    /** Opens an empty tab; refuses (with a dialog) when {@value #MAX_TABS} are open. */
    PaintingTab newTab() {
        if (tabs.getTabCount() >= MAX_TABS) {
            ErrorDialogs.refuse(this, "TRePS keeps at most " + MAX_TABS + " paintings open at once.\nClose a tab, then try again.");
            return null;
        }
        PaintingTab tab = new PaintingTab();
        tabs.addTab(tab.title(), tab);
        tab.onChange(() -> {
            int i = tabs.indexOfComponent(tab);
            if (i >= 0) {
                tabs.setTitleAt(i, tab.title());
                Painting p = tab.painting();
                tabs.setToolTipTextAt(i, p == null || p.source() == null ? null : p.source().toString());
            }
            if (tab == currentTab()) fireTabChange();
        });
        tabs.setSelectedComponent(tab);
        return tab;
    }

    /**
     * Loads {@code file} off the event thread and shows it in the front tab when that tab is empty,
     * otherwise in a new tab. Errors end in a dialog; nothing changes then.
     */
    void openPainting(Path file) {
        PaintingTab current = currentTab();
        PaintingTab target = current != null && current.painting() == null && !loading.contains(current) ? current : newTab();
        if (target == null) return;
        loading.add(target);
        settings.rememberFolder("painting", file);
        target.statusBar().painting("Opening " + file.getFileName() + "...");
        new SwingWorker<Painting, Void>() {
            private long millis;

            @Override protected Painting doInBackground() {
                long t0 = System.nanoTime();
                Painting p = PaintingLoader.open(file);
                p.colour(); // decode here rather than on the event thread
                millis = (System.nanoTime() - t0) / 1_000_000;
                return p;
            }

            @Override protected void done() {
                loading.remove(target);
                try {
                    Painting p = get();
                    target.open(p, millis, StarterChains.forPainting(p));
                    actions.recent().add(file);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    target.statusBar().painting(" ");
                    String shown = ErrorDialogs.show(MainWindow.this, "opening " + file.getFileName(), e.getCause());
                    target.error(shown);
                    if (target.painting() == null && tabs.getTabCount() > 1) removeTab(target);
                }
            }
        }.execute();
    }

    /** Closes {@code tab}, asking first when it has unsaved changes; false when the designer cancelled. */
    boolean closeTab(PaintingTab tab) {
        if (tab == null) return true;
        if (tab.dirty()) {
            tabs.setSelectedComponent(tab);
            String[] options = {"Save chain...", "Discard changes", "Cancel"};
            int answer = JOptionPane.showOptionDialog(this,
                    "\"" + tab.title().replace(" *", "") + "\" has filter changes that are not saved.\nSave the filter chain before closing?",
                    "Unsaved changes", JOptionPane.YES_NO_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE, null, options, options[0]);
            if (answer == 0) {
                if (!actions.saveChain(tab)) return false;
            } else if (answer != 1) {
                return false;
            }
        }
        tab.cancelWork();
        removeTab(tab);
        return true;
    }

    private void removeTab(PaintingTab tab) {
        tabs.remove(tab);
        fireTabChange();
    }

    /** Asks for every dirty tab, then remembers the layout and closes. */
    void closeWindow() {
        List<Path> session = new ArrayList<>();
        for (PaintingTab tab : allTabs()) if (tab.painting() != null && tab.painting().source() != null) session.add(tab.painting().source());
        for (PaintingTab tab : allTabs()) if (!closeTab(tab)) return;
        Preferences.rememberSession(settings, session);
        boolean maximized = (getExtendedState() & MAXIMIZED_BOTH) == MAXIMIZED_BOTH;
        settings.put("window.maximized", Boolean.toString(maximized));
        if (!maximized) settings.windowBounds(getBounds());
        settings.save();
        actions.viewers().closeAll();
        dispose();
    }

    /** Applies a look and feel and remembers it; a failure leaves the current one. */
    void useLookAndFeel(LookAndFeelChoice choice) {
        try {
            choice.apply();
            settings.put("laf", choice.name());
            settings.save();
        } catch (ReflectiveOperationException | javax.swing.UnsupportedLookAndFeelException | RuntimeException e) {
            UiLog.get().log(Level.WARNING, "look and feel " + choice, e);
            ErrorDialogs.refuse(this, "The " + choice.label + " look is not available on this system; keeping the current one.");
        }
    }
}
