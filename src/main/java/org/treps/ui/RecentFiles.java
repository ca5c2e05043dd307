package org.treps.ui;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.event.MenuEvent;
import javax.swing.event.MenuListener;

/**
 * File > Open Recent: the last {@value #MAX} paintings opened, newest first, kept in the settings file (under the
 * user's config folder). Choosing one that has gone removes it, with a one-line notice.
 */
final class RecentFiles {
    static final int MAX = 10;
    private static final String KEY = "recent.";
    private final UiSettings settings;
    private final JMenu menu = new JMenu("Open Recent");
    private final java.awt.Component parent;
    private final Consumer<Path> open;

    RecentFiles(UiSettings settings, java.awt.Component parent, Consumer<Path> open) {
        this.settings = settings;
        this.parent = parent;
        this.open = open;
        menu.setName("menuRecent");
        menu.setMnemonic('R');
        menu.getAccessibleContext().setAccessibleDescription("Reopen one of the last ten paintings");
        menu.addMenuListener(new MenuListener() {
            @Override public void menuSelected(MenuEvent e) { fill(); }
            @Override public void menuDeselected(MenuEvent e) {}
            @Override public void menuCanceled(MenuEvent e) {}
        });
        fill();
    }

    JMenu menu() { return menu; }

    /** The remembered files, newest first. */
    List<Path> files() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String v = settings.get(KEY + i, null);
            if (v != null && !v.isBlank()) out.add(Path.of(v));
        }
        return out;
    }

    /** Puts {@code file} first (once), keeps {@value #MAX}, and saves the settings. */
    void add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> list = files();
        list.remove(abs);
        list.add(0, abs);
        store(list);
    }

    void remove(Path file) {
        List<Path> list = files();
        list.remove(file);
        store(list);
    }

    private void store(List<Path> list) {
        for (int i = 0; i < MAX; i++) settings.put(KEY + i, i < list.size() ? list.get(i).toString() : null);
        settings.save();
        fill();
    }

    /** Rebuilds the submenu: "1 name  (folder)" per file, mnemonics 1-9 and 0. */
    void fill() {
        menu.removeAll();
        List<Path> list = files();
        for (int i = 0; i < list.size(); i++) {
            Path p = list.get(i);
            String digit = Integer.toString((i + 1) % 10);
            JMenuItem item = new JMenuItem(digit + " " + label(p));
            item.setName("recent." + i);
            item.setMnemonic(digit.charAt(0));
            item.setToolTipText(p.toString());
            item.addActionListener(e -> choose(p));
            menu.add(item);
        }
        if (list.isEmpty()) {
            JMenuItem none = new JMenuItem("(none yet)");
            none.setName("recent.none");
            none.setMnemonic('N');
            none.setEnabled(false);
            menu.add(none);
        }
    }

    /** Opens {@code p}, or, when it has gone, drops it from the list and says so in one line. */
    void choose(Path p) {
        if (!Files.exists(p)) {
            remove(p);
            ErrorDialogs.refuse(parent, p + " is no longer there; removed from Open Recent.");
            return;
        }
        open.accept(p);
    }

    /** A stroke painting's folder name (its painting.xml names nothing), else the file name. */
    private static String label(Path p) {
        Path named = p.getFileName() != null && p.getFileName().toString().equals("painting.xml") && p.getParent() != null ? p.getParent() : p;
        return named.getFileName() + "  (" + (named.getParent() == null ? "" : named.getParent()) + ")";
    }
}
