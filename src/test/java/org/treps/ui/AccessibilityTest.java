package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Component;
import java.awt.Container;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.text.JTextComponent;
import org.junit.jupiter.api.Test;

/**
 * Keyboard and screen-reader basics, walked over the real component trees: a label in front of a field names that
 * field (setLabelFor), a button with no words has an accessible name and description, every menu item has a
 * mnemonic no sibling shares.
 */
class AccessibilityTest extends GuiTestBase {

    static List<Component> all(Component root) {
        List<Component> out = new ArrayList<>();
        walk(root, out);
        return out;
    }

    private static void walk(Component c, List<Component> out) {
        out.add(c);
        if (c instanceof JMenu m) walk(m.getPopupMenu(), out);
        if (c instanceof javax.swing.JComponent j && j.getComponentPopupMenu() != null) walk(j.getComponentPopupMenu(), out);
        if (c instanceof Container box) for (Component child : box.getComponents()) walk(child, out);
    }

    static boolean isField(Component c) {
        return c instanceof JTextComponent t && t.isEditable() || c instanceof JSpinner || c instanceof JComboBox
                || c instanceof JSlider || c instanceof JList;
    }

    /** Labels followed in their container by a field, that do not say which field they name. */
    static List<String> untiedLabels(Component root) {
        List<String> bad = new ArrayList<>();
        for (Component c : all(root)) {
            if (!(c instanceof JLabel label) || label.getText() == null || label.getText().isBlank()) continue;
            Container parent = label.getParent();
            if (parent == null) continue;
            Component[] siblings = parent.getComponents();
            for (int i = 0; i < siblings.length - 1; i++)
                if (siblings[i] == label && isField(siblings[i + 1]) && label.getLabelFor() == null)
                    bad.add("'" + label.getText() + "' before " + siblings[i + 1].getClass().getSimpleName() + " " + siblings[i + 1].getName());
        }
        return bad;
    }

    /** Buttons that show no words (an icon, an arrow) and lack an accessible name or description. */
    static List<String> unnamedButtons(Component root) {
        List<String> bad = new ArrayList<>();
        for (Component c : all(root)) {
            if (!(c instanceof AbstractButton b) || c instanceof JMenuItem || lookAndFeelPart(b)) continue;
            String text = b.getText() == null ? "" : b.getText();
            if (text.codePoints().anyMatch(Character::isLetter)) continue;
            var ac = b.getAccessibleContext();
            String name = ac.getAccessibleName(), description = ac.getAccessibleDescription();
            if (name == null || name.isBlank() || !name.codePoints().anyMatch(Character::isLetter) || description == null || description.isBlank())
                bad.add(b.getClass().getSimpleName() + " " + b.getName() + " in " + b.getParent().getClass().getSimpleName() + " '" + text + "' name=" + name + " description=" + description);
        }
        return bad;
    }

    /**
     * The arrows of a spinner, a combo box, a scroll bar or a tab strip: parts the look and feel draws inside one
     * component, which a screen reader announces as that component (its own name and value).
     */
    static boolean lookAndFeelPart(AbstractButton b) {
        Container p = b.getParent();
        return p instanceof JSpinner || p instanceof JComboBox || p instanceof javax.swing.JScrollBar || p instanceof javax.swing.JTabbedPane
                || p instanceof javax.swing.plaf.basic.BasicSplitPaneDivider;
    }

    /** Menu items without a mnemonic, or with one a sibling in the same menu has too. */
    static List<String> menusWithoutMnemonics(JMenuBar bar) {
        List<String> bad = new ArrayList<>();
        Set<Integer> top = new HashSet<>();
        for (Component c : bar.getComponents())
            if (c instanceof JMenu m) {
                if (m.getMnemonic() == 0 || !top.add(m.getMnemonic())) bad.add("menu " + m.getText());
                checkMenu(m.getPopupMenu(), m.getText(), bad);
            }
        return bad;
    }

    private static void checkMenu(JPopupMenu popup, String path, List<String> bad) {
        Set<Integer> seen = new HashSet<>();
        for (Component c : popup.getComponents()) {
            if (!(c instanceof JMenuItem item)) continue;
            String where = path + " > " + item.getText();
            if (item.getMnemonic() == 0) bad.add(where + ": no mnemonic");
            else if (!seen.add(item.getMnemonic())) bad.add(where + ": mnemonic " + (char) item.getMnemonic() + " taken");
            if (item instanceof JMenu sub) checkMenu(sub.getPopupMenu(), where, bad);
        }
    }

    @Test void the_main_window_with_a_painting_open() {
        openStrokes();
        assertThat(onEdt(() -> untiedLabels(main))).as("labels without setLabelFor").isEmpty();
        assertThat(onEdt(() -> unnamedButtons(main))).as("wordless buttons without accessible name/description").isEmpty();
        assertThat(onEdt(() -> menusWithoutMnemonics(main.getJMenuBar()))).as("menu items").isEmpty();
    }

    @Test void the_camera_calibration_dialog() {
        chooseMenu("menu.camera");
        waitFor("the camera dialog", () -> main.actions().cameraDialog() != null && main.actions().cameraDialog().isShowing(), 20);
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        assertThat(onEdt(() -> untiedLabels(d))).as("labels without setLabelFor").isEmpty();
        assertThat(onEdt(() -> unnamedButtons(d))).as("wordless buttons").isEmpty();
        onEdt(() -> { d.dispose(); return null; });
    }

    PaintingTab openStrokes() {
        Path folder = Path.of("samples", "astronaut-dabs").toAbsolutePath();
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null, 20);
        return onEdt(main::currentTab);
    }
}
