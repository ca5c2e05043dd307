package org.treps.ui;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BoxLayout;
import javax.swing.JCheckBox;
import javax.swing.JOptionPane;
import javax.swing.JPanel;

/** Edit > Preferences: whether the window reopens the last session's tabs; the session itself is kept here too. */
final class Preferences {
    static final String REOPEN = "session.reopen";
    private static final String TAB = "session.tab.";

    private Preferences() {}

    static boolean reopenTabs(UiSettings s) { return "true".equals(s.get(REOPEN, "false")); }

    /** The paintings open when the window last closed that still exist, in tab order. */
    static List<Path> lastSession(UiSettings s) {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MainWindow.MAX_TABS; i++) {
            String v = s.get(TAB + i, null);
            if (v != null && Files.exists(Path.of(v))) out.add(Path.of(v));
        }
        return out;
    }

    static void rememberSession(UiSettings s, List<Path> paintings) {
        for (int i = 0; i < MainWindow.MAX_TABS; i++)
            s.put(TAB + i, i < paintings.size() ? paintings.get(i).toAbsolutePath().toString() : null);
    }

    static void show(Component parent, UiSettings s) {
        JCheckBox reopen = new JCheckBox("Reopen the last session's tabs at start", reopenTabs(s));
        reopen.setName("prefs.reopenTabs");
        reopen.setMnemonic('R');
        reopen.getAccessibleContext().setAccessibleDescription("When TRePS starts without a painting, open the paintings that were open when it closed");
        JPanel panel = new JPanel();
        panel.setLayout(new BoxLayout(panel, BoxLayout.Y_AXIS));
        panel.add(reopen);
        int answer = JOptionPane.showConfirmDialog(parent, panel, "Preferences", JOptionPane.OK_CANCEL_OPTION, JOptionPane.PLAIN_MESSAGE);
        if (answer != JOptionPane.OK_OPTION) return;
        s.put(REOPEN, Boolean.toString(reopen.isSelected()));
        s.save();
    }
}
