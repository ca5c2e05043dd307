package org.treps.ui;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.JOptionPane;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Condition;
import org.assertj.swing.timing.Pause;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;

/** Starts the real main window under a robot, with settings and log in a temp folder. */
@org.junit.jupiter.api.Timeout(value = 120, unit = TimeUnit.SECONDS)
abstract class GuiTestBase {
    @TempDir static Path configDir;
    @TempDir Path work;
    Robot robot;
    FrameFixture window;
    MainWindow main;

    @BeforeEach void start() {
        System.setProperty(UiSettings.DIR_PROPERTY, configDir.toString());
        robot = BasicRobot.robotWithNewAwtHierarchy();
        robot.settings().delayBetweenEvents(10);
        robot.settings().eventPostingDelay(20);
        main = GuiActionRunner.execute(() -> TrepsGui.open(null));
        window = new FrameFixture(robot, main);
    }

    @AfterEach void stop() {
        // a test that failed half-way can leave a viewer open: close it as the application does (its Java 3D universe
        // first), since the robot's clean-up only disposes frames, and a Canvas3D disposed under a live universe once
        // left the shared renderer thread holding the AWT lock, which hung the next GUI test's close for good
        if (main != null) GuiActionRunner.execute(() -> { main.actions().viewers().closeAll(); return null; });
        if (window != null) window.cleanUp();
    }

    /** A small seeded stroke painting ("dabs", 96x64, 40 strokes) opened and built through the toolbar; its tab. */
    PaintingTab builtStrokes() {
        Path folder = TestPaintings.strokes(work.resolve("dabs"), 96, 64, 40);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null, 20);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
        return tab;
    }

    /** A seeded test image with some structure, written as PNG. */
    Path image(String name, int w, int h) throws IOException {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        java.util.Random r = new java.util.Random(42);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int g = ((x / 8 + y / 8) % 2 == 0 ? 200 : 60) + r.nextInt(20);
                img.setRGB(x, y, g << 16 | (g / 2) << 8 | (255 - g));
            }
        Path file = work.resolve(name);
        ImageIO.write(img, "png", file.toFile());
        return file;
    }

    /** Runs {@code r} on the event thread without waiting: for calls that open a modal dialog. */
    static void later(Runnable r) {
        javax.swing.SwingUtilities.invokeLater(r);
    }

    /**
     * Adds a filter through the pane's Add button and its pop-up list, as a click on each does: the list
     * must show the item, the item's action runs on the event thread, and the list closes. The robot's
     * clicks into the pop-up were lost under load, and a list left open put a second "add.NAME" item in
     * reach of the finder.
     */
    void addFilter(String side, String name) {
        press(window.button(side + ".add"));
        var matcher = new org.assertj.swing.core.NameMatcher("add." + name, javax.swing.JMenuItem.class, true);
        waitFor("the add list shows " + name, () -> robot.finder().findAll(matcher).size() == 1, 10);
        javax.swing.JMenuItem item = (javax.swing.JMenuItem) robot.finder().find(matcher);
        onEdt(() -> {
            item.doClick(0);
            javax.swing.MenuSelectionManager.defaultManager().clearSelectedPath();
            return null;
        });
        waitFor("the add list is closed", () -> !item.isShowing(), 10);
        robot.waitForIdle();
    }

    /**
     * Answers the option pane by its button labelled {@code text}, as a click on it does, and waits until
     * the dialog is gone. A robot click on the button was now and then lost under Xvfb: the dialog stayed,
     * the test went on, and the next {@code optionPane()} found two (MainWindowTest, MapFilesGuiTest).
     */
    void answer(JOptionPaneFixture pane, String text) {
        JOptionPane target = pane.target();
        javax.swing.JButton button = (javax.swing.JButton) robot.finder().find(target, new org.assertj.swing.core.GenericTypeMatcher<javax.swing.JButton>(javax.swing.JButton.class, true) {
            @Override protected boolean isMatching(javax.swing.JButton b) { return text.equals(b.getText()); }
        });
        waitFor("button " + text + " showing and enabled", () -> button.isShowing() && button.isEnabled(), 10);
        later(() -> button.doClick(0));
        waitFor("the dialog answered " + text + " is gone", () -> !target.isShowing(), 10);
        robot.waitForIdle();
    }

    void ok(JOptionPaneFixture pane) { answer(pane, "OK"); }

    /**
     * Approves the file chooser as its approve button does (which also takes the name typed in the name
     * field) and waits until the chooser is gone. The robot's click on the button was lost at load 7-10:
     * the chooser stayed open and the export never ran ("Timed out waiting for the normal map is written").
     */
    void approve(org.assertj.swing.fixture.JFileChooserFixture chooser) {
        javax.swing.JFileChooser target = chooser.target();
        press(chooser.approveButton());
        waitFor("the file chooser is gone", () -> !target.isShowing(), 10);
    }

    /**
     * Puts {@code name} in the chooser's file-name field as typing it would leave it. The fixture's setText
     * first moves the keyboard focus there through the robot, which fails when the focus change is slow to come.
     */
    void fileName(org.assertj.swing.fixture.JFileChooserFixture chooser, String name) {
        javax.swing.text.JTextComponent field = chooser.fileNameTextBox().target();
        onEdt(() -> { field.setText(name); return null; });
    }

    /**
     * Sets a number spinner's value as a typed and committed entry does, in the model's own number type
     * (the robot's typing lost keystrokes under load).
     */
    void setSpinner(org.assertj.swing.fixture.JSpinnerFixture spinner, double value) {
        javax.swing.JSpinner target = spinner.target();
        onEdt(() -> {
            target.setValue(target.getValue() instanceof Integer ? (Object) (int) value : (Object) value);
            return null;
        });
        robot.waitForIdle();
    }

    /** Selects the combo box entry shown as {@code text}, as picking it from the open list does. */
    void select(org.assertj.swing.fixture.JComboBoxFixture combo, String text) {
        int index = java.util.Arrays.asList(combo.contents()).indexOf(text);
        org.assertj.core.api.Assertions.assertThat(index).as("%s offers %s", combo.target().getName(), text).isNotNegative();
        javax.swing.JComboBox<?> target = combo.target();
        onEdt(() -> { target.setSelectedIndex(index); return null; });
        robot.waitForIdle();
    }

    /**
     * Drags a slider to {@code value} as a mouse drag does: the value passes through the steps between
     * while it is adjusting, and lands when the drag ends. The robot's press, moves and release were lost
     * under load like its clicks.
     */
    void slide(org.assertj.swing.fixture.JSliderFixture slider, int value) {
        javax.swing.JSlider target = slider.target();
        onEdt(() -> {
            target.setValueIsAdjusting(true);
            int from = target.getValue(), step = value > from ? 1 : -1;
            for (int v = from; v != value; v += step) target.setValue(v);
            target.setValue(value);
            target.setValueIsAdjusting(false);
            return null;
        });
        robot.waitForIdle();
    }

    /**
     * Chooses the menu item named {@code name} as a click on it does: the item must exist and be enabled,
     * and its action runs on the event thread (queued, so that a modal dialog it opens does not block the
     * test), which the robot then waits to drain. The robot's own walk through a menu (open it, move
     * down, click) lost clicks on a loaded 2-core machine: at_most_ten_tabs counted 9 tabs after 10
     * clicks, and the second tab of a_second_tab_holds_an_image... never came. The item and its action
     * are under test here, not Swing's pop-up menus.
     */
    void chooseMenu(String name) {
        javax.swing.JMenuItem item = (javax.swing.JMenuItem) robot.finder().find(new org.assertj.swing.core.NameMatcher(name, javax.swing.JMenuItem.class));
        org.assertj.core.api.Assertions.assertThat(onEdt(item::isEnabled)).as("menu item %s is enabled", name).isTrue();
        later(item::doClick);
        robot.waitForIdle();
    }

    /**
     * Starts editing a tree row as F2 does (the tree's own startEditingAtPath), and waits for the editor.
     * A robot double click is two clicks that must land within the desktop's double-click interval: on
     * a loaded machine they arrived as two single clicks, the editor never opened, and FilterTreeTest
     * failed looking for it.
     */
    void editRow(org.assertj.swing.fixture.JTreeFixture tree, int row) {
        onEdt(() -> {
            javax.swing.JTree t = tree.target();
            t.setSelectionRow(row);
            t.startEditingAtPath(t.getPathForRow(row));
            return null;
        });
        waitFor("the editor of row " + row, () -> tree.target().isEditing(), 10);
        robot.waitForIdle();
    }

    /**
     * Presses a button as a click on it does (its doClick, queued on the event thread), once it is
     * showing and enabled, and waits for the event queue to drain. On a machine at load 20-30 the
     * robot's press and release were now and then lost, and the test went on as if it had clicked.
     */
    void press(org.assertj.swing.fixture.AbstractButtonFixture<?, ?> button) {
        javax.swing.AbstractButton b = button.target();
        waitFor("button " + b.getName() + " showing and enabled", () -> b.isShowing() && b.isEnabled(), 10);
        later(b::doClick);
        robot.waitForIdle();
    }

    /** Selects a tree row as a click on it does, and waits until it is selected (the robot's click was lost under load). */
    void selectRow(org.assertj.swing.fixture.JTreeFixture tree, int row) {
        onEdt(() -> { tree.target().setSelectionRow(row); return null; });
        waitFor("row " + row + " selected", () -> tree.target().isRowSelected(row), 10);
        robot.waitForIdle();
    }

    <T> T onEdt(java.util.concurrent.Callable<T> c) {
        return GuiActionRunner.execute(c);
    }

    void waitFor(String what, java.util.function.BooleanSupplier test, int seconds) {
        Pause.pause(new Condition(what) {
            @Override public boolean test() { return GuiActionRunner.execute(test::getAsBoolean); }
        }, Timeout.timeout(seconds, TimeUnit.SECONDS));
    }

    PaintingTab openImage(Path file) {
        GuiActionRunner.execute(() -> main.openPainting(file));
        waitFor("the painting is open", () -> main.currentTab() != null && main.currentTab().painting() != null
                && main.currentTab().painting().source().equals(file), 20);
        return onEdt(main::currentTab);
    }

    static boolean exists(Path p) { return Files.exists(p); }
}
