package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import javax.swing.JMenuItem;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.junit.jupiter.api.Test;

class MainWindowTest extends GuiTestBase {

    @Test void every_menu_item_has_a_tooltip_and_the_key_ones_show_their_shortcut() {
        for (UiAction a : main.actions().all()) {
            assertThat(a.tooltip()).as(a.id()).isNotBlank();
        }
        JMenuItem open = window.menuItem("menu.openImage").target();
        assertThat(open.getAccelerator()).isNotNull();
        assertThat(window.menuItem("menu.build").target().getAccelerator()).isNotNull();
        assertThat(window.menuItem("menu.undo").target().getAccelerator()).isNotNull();
        assertThat(window.button("tool.build").target().getToolTipText()).contains("F5");
    }

    @Test void opening_an_image_names_the_tab_and_shows_its_size() throws Exception {
        Path file = image("grid.png", 96, 64);
        PaintingTab tab = openImage(file);
        assertThat(onEdt(() -> window.target().getTitle())).contains("TRePS");
        window.tabbedPane("tabs").requireTitle("grid", org.assertj.swing.data.Index.atIndex(0));
        window.label("paintingInfo").requireText(java.util.regex.Pattern.compile("96 x 64, plain image, loaded in \\d+ ms"));
        assertThat(onEdt(() -> tab.imagePane().image(PreviewMode.COLOUR).getWidth())).isEqualTo(96);
    }

    @Test void a_file_that_is_not_an_image_gives_a_plain_error_and_no_tab() throws Exception {
        Path bad = work.resolve("notes.png");
        java.nio.file.Files.writeString(bad, "not a picture");
        onEdt(() -> { main.openPainting(bad); return null; });
        JOptionPaneFixture dialog = window.optionPane(org.assertj.swing.timing.Timeout.timeout(10_000));
        dialog.requireErrorMessage();
        assertThat(dialog.target().getMessage().toString()).contains("notes.png").doesNotContain("Exception");
        ok(dialog);
        assertThat(onEdt(() -> main.currentTab().painting())).isNull();
    }

    @Test void closing_a_tab_with_unsaved_changes_asks_and_cancel_keeps_it() throws Exception {
        PaintingTab tab = openImage(image("a.png", 32, 32));
        selectRow(window.tree("textureTree"), 0);
        press(window.button("texture.toggle"));
        window.tabbedPane("tabs").requireTitle("a *", org.assertj.swing.data.Index.atIndex(0));
        chooseMenu("menu.closeTab");
        JOptionPaneFixture ask = window.optionPane();
        ask.requireWarningMessage();
        answer(ask, "Cancel");
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(1);
        chooseMenu("menu.closeTab");
        answer(window.optionPane(), "Discard changes");
        assertThat(onEdt(() -> main.tabs().getTabCount())).isZero();
    }

    @Test void at_most_ten_tabs() {
        for (int i = 1; i < MainWindow.MAX_TABS; i++) chooseMenu("menu.newTab");
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(MainWindow.MAX_TABS);
        chooseMenu("menu.newTab");
        ok(window.optionPane().requireErrorMessage());
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(MainWindow.MAX_TABS);
    }

    @Test void look_and_feel_choice_is_remembered() {
        chooseMenu("laf.FLAT_DARK");
        assertThat(onEdt(() -> LookAndFeelChoice.FLAT_DARK.isCurrent())).isTrue();
        assertThat(UiSettings.load().get("laf", null)).isEqualTo("FLAT_DARK");
        // later switches straight through the window: menu navigation after a look change is slow under a robot
        onEdt(() -> { main.useLookAndFeel(LookAndFeelChoice.NIMBUS); return null; });
        assertThat(onEdt(() -> LookAndFeelChoice.NIMBUS.isCurrent())).isTrue();
        assertThat(UiSettings.load().get("laf", null)).isEqualTo("NIMBUS");
        onEdt(() -> { main.useLookAndFeel(LookAndFeelChoice.FLAT_LIGHT); return null; });
    }

    @Test void the_about_box_names_the_log_file() {
        chooseMenu("menu.about");
        JOptionPaneFixture about = window.optionPane();
        assertThat(about.textBox("aboutText").text()).contains(UiLog.path().toString());
        ok(about);
    }

    @Test void window_layout_and_last_folder_come_back_after_a_restart() throws Exception {
        Path file = image("grid.png", 64, 48);
        openImage(file);
        onEdt(() -> { main.setExtendedState(java.awt.Frame.NORMAL); main.setBounds(40, 30, 1100, 700); return null; });
        onEdt(() -> { main.closeWindow(); return null; });
        assertThat(onEdt(main::isDisplayable)).isFalse();
        window.cleanUp();
        MainWindow again = onEdt(() -> TrepsGui.open(null));
        window = new org.assertj.swing.fixture.FrameFixture(robot, again);
        java.awt.Rectangle bounds = onEdt(() -> again.getBounds());
        assertThat(bounds).isEqualTo(new java.awt.Rectangle(40, 30, 1100, 700));
        assertThat(again.settings().folder("painting")).isEqualTo(work.toAbsolutePath());
    }

    @Test void the_image_pane_fits_shows_one_to_one_and_pans() throws Exception {
        PaintingTab tab = openImage(image("big.png", 1600, 1200));
        ImagePane pane = tab.imagePane();
        double fit = onEdt(pane::zoom);
        assertThat(fit).isLessThan(1);
        press(window.button("zoomActual"));
        assertThat(onEdt(pane::zoom)).isEqualTo(1.0);
        java.awt.Point centre = onEdt(() -> new java.awt.Point(pane.getWidth() / 2, pane.getHeight() / 2));
        java.awt.Point before = onEdt(pane::origin);
        // the drag as the pane's listeners receive it, posted on the event thread: the robot's press,
        // move and release through Xvfb were lost now and then at load 20-30 (the origin never moved)
        onEdt(() -> {
            long t = System.currentTimeMillis();
            int b1 = java.awt.event.InputEvent.BUTTON1_DOWN_MASK;
            pane.dispatchEvent(new java.awt.event.MouseEvent(pane, java.awt.event.MouseEvent.MOUSE_PRESSED, t, b1, centre.x, centre.y, 1, false,
                    java.awt.event.MouseEvent.BUTTON1));
            pane.dispatchEvent(new java.awt.event.MouseEvent(pane, java.awt.event.MouseEvent.MOUSE_DRAGGED, t + 20, b1, centre.x + 60, centre.y + 40, 0,
                    false, java.awt.event.MouseEvent.NOBUTTON));
            pane.dispatchEvent(new java.awt.event.MouseEvent(pane, java.awt.event.MouseEvent.MOUSE_RELEASED, t + 40, 0, centre.x + 60, centre.y + 40, 1,
                    false, java.awt.event.MouseEvent.BUTTON1));
            return null;
        });
        assertThat(onEdt(pane::origin)).isEqualTo(new java.awt.Point(before.x + 60, before.y + 40));
        press(window.button("zoomFit"));
        assertThat(onEdt(pane::zoom)).isEqualTo(fit);
    }

    @Test void internal_errors_point_to_the_log_and_keep_the_trace_out_of_the_dialog() throws Exception {
        IllegalStateException bug = new IllegalStateException("index 7 out of bounds");
        later(() -> ErrorDialogs.show(main, "building the sample", bug));
        JOptionPaneFixture dialog = window.optionPane();
        String text = dialog.target().getMessage().toString();
        assertThat(text).contains("building the sample").contains(UiLog.path().toString()).doesNotContain("IllegalStateException");
        ok(dialog);
        for (var h : UiLog.get().getHandlers()) h.flush();
        assertThat(java.nio.file.Files.readString(UiLog.path())).contains("IllegalStateException: index 7 out of bounds");
    }

    @Test void the_shortcut_list_names_every_accelerator() {
        chooseMenu("menu.shortcuts");
        JOptionPaneFixture list = window.optionPane();
        var table = list.table("shortcutTable");
        assertThat(table.target().getRowCount()).isGreaterThan(20);
        assertThat(java.util.Arrays.stream(table.contents()).map(row -> row[1])).contains("F5", "Ctrl+Z");
        ok(list);
    }

    @Test void closing_the_window_with_unsaved_changes_asks_first() throws Exception {
        openImage(image("b.png", 32, 32));
        selectRow(window.tree("textureTree"), 0);
        press(window.button("texture.toggle"));
        window.close();
        JOptionPaneFixture ask = window.optionPane();
        assertThat(ask.target().getMessage().toString()).contains("not saved");
        answer(ask, "Cancel");
        assertThat(onEdt(main::isDisplayable)).isTrue();
    }
}
