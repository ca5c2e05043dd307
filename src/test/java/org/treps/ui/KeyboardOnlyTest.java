package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Component;
import java.awt.KeyboardFocusManager;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.swing.JFileChooser;
import javax.swing.JMenuItem;
import javax.swing.text.JTextComponent;
import org.junit.jupiter.api.Test;

/**
 * Open, build, view and export a mesh with the keyboard alone: shortcuts, the menu's mnemonics and typing in the
 * file choosers, through the robot's key presses (no clicks, no method calls that stand in for a key).
 */
class KeyboardOnlyTest extends GuiTestBase {

    Component focusOwner() {
        return onEdt(() -> KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner());
    }

    /** A key with the modifier keys held down round it, as a person presses a shortcut. */
    void key(int code, int modifiers) {
        int[] held = {(modifiers & InputEvent.CTRL_DOWN_MASK) != 0 ? KeyEvent.VK_CONTROL : 0,
                (modifiers & InputEvent.ALT_DOWN_MASK) != 0 ? KeyEvent.VK_ALT : 0, (modifiers & InputEvent.SHIFT_DOWN_MASK) != 0 ? KeyEvent.VK_SHIFT : 0};
        for (int k : held) if (k != 0) robot.pressKey(k);
        robot.pressAndReleaseKey(code);
        for (int i = held.length - 1; i >= 0; i--) if (held[i] != 0) robot.releaseKey(held[i]);
        robot.waitForIdle();
    }

    /**
     * What a desktop's window manager does when a dialog or another window closes: the main window gets the keyboard
     * focus back. Xvfb runs no window manager, and the X server then leaves the focus nowhere.
     */
    void focusBack() {
        if (!onEdt(main::isFocused)) onEdt(() -> { main.toFront(); main.requestFocus(); return null; });
        waitFor("the main window has the focus again", () -> main.isFocused(), 20);
    }

    JFileChooser showingChooser(String name) {
        var matcher = new org.assertj.swing.core.NameMatcher(name, JFileChooser.class, true);
        waitFor("the " + name + " dialog", () -> robot.finder().findAll(matcher).size() == 1, 20);
        return (JFileChooser) robot.finder().find(matcher);
    }

    /** Types {@code path} into the focused file-name field, replacing what it holds, and presses Enter. */
    void typePathAndEnter(JFileChooser chooser, Path path) {
        waitFor("the file name field has the focus", () -> focusOwner() instanceof JTextComponent t && t.isShowing()
                && javax.swing.SwingUtilities.isDescendingFrom(t, chooser), 10);
        JTextComponent field = (JTextComponent) focusOwner();
        key(KeyEvent.VK_A, InputEvent.CTRL_DOWN_MASK);
        robot.enterText(path.toString());
        waitFor("the path is typed", () -> field.getText().equals(path.toString()), 20);
        key(KeyEvent.VK_ENTER, 0);
        waitFor("the chooser is gone", () -> !chooser.isShowing(), 10);
    }

    @Test void open_build_view_and_export_a_mesh_without_the_mouse() throws Exception {
        waitFor("the main window has the focus", () -> main.isFocused(), 20);

        key(KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK);
        Path xml = Path.of("samples", "astronaut-dabs", "painting.xml").toAbsolutePath();
        typePathAndEnter(showingChooser("chooser.painting"), xml);
        waitFor("the painting is open", () -> main.currentTab() != null && main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);

        focusBack();
        key(KeyEvent.VK_F5, 0);
        waitFor("the build finished", () -> !tab.building() && tab.height() != null && tab.normal() != null, 120);

        key(KeyEvent.VK_3, InputEvent.CTRL_DOWN_MASK);   // View as Phong
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        var viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        waitFor("the viewer has the focus", () -> viewer.frame().isFocused(), 20);
        key(KeyEvent.VK_ESCAPE, 0);
        waitFor("Esc closed the viewer", () -> !viewer.frame().isShowing(), 20);

        focusBack();
        JMenuItem exportMesh = (JMenuItem) robot.finder().find(new org.assertj.swing.core.NameMatcher("menu.exportMesh", JMenuItem.class));
        int mnemonic = onEdt(exportMesh::getMnemonic);
        assertThat(mnemonic).isNotZero();
        key(KeyEvent.VK_M, InputEvent.ALT_DOWN_MASK);    // the Maps menu
        waitFor("the Maps menu is open", exportMesh::isShowing, 10);
        key(mnemonic, 0);
        Path mesh = work.resolve("keyboard.stl");
        typePathAndEnter(showingChooser("chooser.export"), mesh);
        waitFor("the mesh is written", () -> Files.isRegularFile(mesh) && sizeOf(mesh) > 84, 120);
        // a binary STL: 80-byte header, a triangle count, 50 bytes a triangle
        long triangles = Integer.toUnsignedLong(java.nio.ByteBuffer.wrap(Files.readAllBytes(mesh), 80, 4).order(java.nio.ByteOrder.LITTLE_ENDIAN).getInt());
        assertThat(sizeOf(mesh)).isEqualTo(84 + 50 * triangles);
        assertThat(triangles).isGreaterThan(100);
    }

    static long sizeOf(Path p) {
        try {
            return Files.size(p);
        } catch (java.io.IOException e) {
            return -1;
        }
    }
}
