package org.treps.ui;

import java.awt.Component;
import java.awt.Dimension;
import javax.swing.JOptionPane;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.table.DefaultTableModel;
import org.treps.model.TrepsVersion;

/** The Help menu's dialogs: the list of shortcuts, the About box (the user guide is {@link GuideViewer}). */
final class HelpDialogs {
    private HelpDialogs() {}

    static void shortcuts(Component parent, Iterable<UiAction> actions) {
        DefaultTableModel model = new DefaultTableModel(new Object[] {"Command", "Shortcut", "What it does"}, 0) {
            @Override public boolean isCellEditable(int row, int column) { return false; }
        };
        for (UiAction a : actions)
            if (a.accelerator() != null) model.addRow(new Object[] {a.label(), UiAction.shortcutText(a.accelerator()), a.tooltip()});
        model.addRow(new Object[] {"Pan / zoom", "drag / wheel", "In the image pane"});
        model.addRow(new Object[] {"Edit a parameter", "F2 or double-click", "In a filter tree"});
        JTable table = new JTable(model);
        table.setName("shortcutTable");
        table.getColumnModel().getColumn(2).setPreferredWidth(420);
        JScrollPane pane = new JScrollPane(table);
        pane.setPreferredSize(new Dimension(760, 420));
        JOptionPane.showMessageDialog(parent, pane, "Keyboard shortcuts", JOptionPane.PLAIN_MESSAGE);
    }

    static void about(Component parent, UiSettings settings) {
        String text = TrepsVersion.line() + " - Thick Realistic Paint Surfaces\n"
                + "Impasto height and normal maps from paintings, lit in 3D.\n\n"
                + "Settings: " + settings.file() + "\n"
                + "Log file (error details): " + UiLog.path() + "\n\n"
                + "Java " + System.getProperty("java.version") + ", " + javax.swing.UIManager.getLookAndFeel().getName();
        JTextArea area = new JTextArea(text);
        area.setName("aboutText");
        area.setEditable(false);
        area.setOpaque(false);
        JOptionPane.showMessageDialog(parent, area, "About TRePS", JOptionPane.INFORMATION_MESSAGE);
    }
}
