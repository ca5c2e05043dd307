package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.assertj.swing.fixture.DialogFixture;
import org.junit.jupiter.api.Test;

/** File > Capture from photos... on the Blender Cycles photos of src/test/resources/capture. */
class CaptureDialogTest extends GuiTestBase {
    static final Path SET = Path.of("src/test/resources/capture/diffuse").toAbsolutePath();

    CaptureDialog open() {
        chooseMenu("menu.captureFromPhotos");
        window.dialog("captureDialog").requireVisible();
        return onEdt(() -> main.actions().captureDialog());
    }

    @Test void an_lp_file_shows_its_lights_fits_previews_and_opens_as_a_tab() throws Exception {
        CaptureDialog d = open();
        DialogFixture dialog = window.dialog("captureDialog");
        Path out = work.resolve("captured");
        onEdt(() -> { d.fill(SET.resolve("lights.lp"), CaptureDialog.SPHERE_AT, "207.4,48.6,38.4", "0.25", out); return null; });
        // an LP file with a sphere: the file's lights (shown before the fit), the sphere kept out of it
        assertThat(onEdt(() -> d.plot().lights().count())).as("the LP file's lights, before the fit").isEqualTo(24);
        press(dialog.button("capture.run"));
        waitFor("the capture opened as a tab", () -> main.currentTab() != null && main.currentTab().painting() != null
                && main.currentTab().painting().measured() != null, 60);
        assertThat(onEdt(() -> d.preview().getIcon())).as("the normal map's preview").isNotNull();
        assertThat(onEdt(() -> d.status().getText())).contains("relief depth").contains("mm");
        for (String f : List.of("lights_normal_gl.png", "lights_height.png", "lights_albedo.png", "capture.json")) assertThat(out.resolve(f)).exists();
        assertThat(onEdt(() -> main.currentTab().painting().measured().depthMm())).isBetween(2.8, 3.8);
        // the measured surface has no chain: the tab says so where the filter trees would be, and no chain action is offered
        window.label("measuredNote").requireVisible();
        assertThat(window.label("measuredNote").text()).contains("24 photos").contains("no filter chain");
        assertThat(window.robot().finder().findAll(c -> c instanceof ChainPanes && c.isShowing())).as("chain trees showing").isEmpty();
        for (String id : List.of("loadChain", "saveChain", "presetStandard"))
            assertThat(onEdt(() -> main.actions().get(id).isEnabled())).as(id + " on a capture's tab").isFalse();
        assertThat(onEdt(() -> main.currentTab().litLighting().linearLight())).as("a capture's albedo is lit in linear light").isTrue();
    }

    @Test void a_folder_with_a_sphere_finds_the_lights() throws Exception {
        CaptureDialog d = open();
        Path out = work.resolve("from-sphere");
        onEdt(() -> { d.fill(SET, CaptureDialog.SPHERE_AUTO, null, null, out); return null; });
        assertThat(onEdt(() -> d.plot().lights())).as("no lights known before the sphere is read").isNull();
        press(window.dialog("captureDialog").button("capture.run"));
        waitFor("the lights found on the sphere", () -> !d.busy() && d.plot().lights() != null, 60);
        assertThat(onEdt(() -> d.plot().lights().count())).isEqualTo(24);
        assertThat(Files.readAllLines(out.resolve("diffuse.lp"))).hasSize(25);
        // the capture then opens as a tab, loaded by a worker that at the end saves the recent files into the settings
        // folder: a test that stopped here once had that save land while JUnit was deleting the folder
        waitFor("the capture opened as a tab", () -> main.currentTab() != null && main.currentTab().painting() != null
                && main.currentTab().painting().measured() != null, 60);
    }

    @Test void a_bad_lp_file_is_a_dialog_and_nothing_is_written() throws Exception {
        Path bad = work.resolve("bad.lp");
        Files.writeString(bad, "5\n" + SET.resolve("00.png") + " 1 0 1\n");
        CaptureDialog d = open();
        Path out = work.resolve("never");
        onEdt(() -> { d.fill(bad, CaptureDialog.FROM_LP, null, null, out); return null; });
        assertThat(onEdt(() -> d.status().getText())).contains("says 5 photos but 1 line follows");
        press(window.dialog("captureDialog").button("capture.run"));
        var pane = window.dialog("captureDialog").optionPane();
        pane.requireErrorMessage();
        assertThat(pane.target().getMessage().toString()).contains("bad.lp:1: says 5 photos but 1 line follows");
        pane.okButton().click();
        assertThat(out).doesNotExist();
    }
}
