package org.treps.ui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JOptionPane;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.table.DefaultTableModel;
import org.treps.model.TrepsVersion;

/** The Help menu: the user guide, the list of shortcuts, the About box. */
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

    static void userGuide(Component parent) {
        Path guide = findGuide();
        String text;
        try {
            text = guide == null ? "The user guide (docs/user-guide.md) is not next to this installation."
                    : Files.readString(guide, StandardCharsets.UTF_8);
        } catch (IOException e) {
            text = "Cannot read " + guide + ": " + e.getMessage();
        }
        JTextArea area = new JTextArea(text);
        area.setName("userGuideText");
        area.setEditable(false);
        area.setLineWrap(true);
        area.setWrapStyleWord(true);
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 13));
        area.setCaretPosition(0);
        JScrollPane pane = new JScrollPane(area);
        pane.setPreferredSize(new Dimension(820, 600));
        JOptionPane.showMessageDialog(parent, pane, "TRePS user guide" + (guide == null ? "" : " - " + guide), JOptionPane.PLAIN_MESSAGE);
    }

    /** docs/user-guide.md in the working folder or beside the jar's folder (target/../docs). */
    static Path findGuide() {
        List<Path> candidates = new ArrayList<>();
        candidates.add(Path.of("docs", "user-guide.md"));
        try {
            Path code = Path.of(HelpDialogs.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            for (Path p = code; p != null; p = p.getParent()) candidates.add(p.resolve("docs").resolve("user-guide.md"));
        } catch (URISyntaxException | RuntimeException e) {
            // no code source (unusual class loader): the working folder is the only guess
        }
        for (Path c : candidates) if (Files.isRegularFile(c)) return c.toAbsolutePath();
        return null;
    }
}
