package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.Test;
import org.treps.web.WebExport;

/** File > Export web page: the folder the CLI writes, from the tab's surface; a stranger's folder refused with a dialog. */
class WebPageGuiTest extends GuiTestBase {

    @Test void export_a_web_page_through_the_file_menu() throws Exception {
        builtStrokes();
        Path page = work.resolve("out").resolve("dabs-web");
        Files.createDirectories(page.getParent());
        chooseMenu("menu.exportWeb");
        var chooser = window.fileChooser(Timeout.timeout(10_000));
        var target = chooser.target();
        // the suggested name, in the folder the test's settings point at
        onEdt(() -> { target.setSelectedFile(page.toFile()); return null; });
        assertThat(chooser.fileNameTextBox().target().getText()).isEqualTo("dabs-web");
        approve(chooser);
        waitFor("the page is written", () -> exists(page.resolve(WebExport.MARKER)), 60);
        for (String f : WebExport.FILES) assertThat(page.resolve(f)).exists();
        assertThat(Files.readString(page.resolve("scene.js"))).contains("\"width\": 96").contains("\"height\": 64").contains("\"relief\": {");
    }

    @Test void a_folder_that_is_not_an_earlier_export_is_refused_with_a_dialog() throws Exception {
        PaintingTab tab = builtStrokes();
        Path theirs = Files.createDirectories(work.resolve("theirs"));
        Files.writeString(theirs.resolve("index.html"), "their page");
        later(() -> main.actions().webPages().export(tab, theirs, r -> { }));
        JOptionPaneFixture dialog = window.optionPane(Timeout.timeout(30_000));
        dialog.requireErrorMessage();
        assertThat(dialog.target().getMessage().toString()).contains("theirs").contains("is not a page treps web wrote");
        ok(dialog);
        assertThat(Files.readString(theirs.resolve("index.html"))).isEqualTo("their page");
    }
}
