package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.Transferable;
import java.awt.datatransfer.UnsupportedFlavorException;
import java.io.File;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.JEditorPane;
import javax.swing.TransferHandler;
import javax.swing.event.HyperlinkEvent;
import javax.swing.text.Element;
import javax.swing.text.ElementIterator;
import javax.swing.text.html.HTML;
import javax.swing.text.html.HTMLDocument;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.Test;
import org.treps.io.chain.ChainFiles;
import org.treps.io.chain.ChainPresets;

/** Open Recent, drop to open, the rendered user guide and the reopened session: the habits of daily use. */
class EverydayGuiTest extends GuiTestBase {

    RecentFiles recent() { return onEdt(() -> main.actions().recent()); }

    @Test void open_recent_keeps_ten_newest_first_persists_and_drops_a_vanished_file() throws Exception {
        Path a = image("a.png", 40, 30), b = image("b.png", 40, 30);
        openImage(a);
        onEdt(() -> { main.newTab(); return null; });
        openImage(b);
        waitFor("both are recent", () -> main.actions().recent().files().size() >= 2, 10);
        assertThat(recent().files()).startsWith(b, a);

        for (int i = 0; i < 11; i++) {
            Path extra = image("extra" + i + ".png", 8, 8);
            onEdt(() -> { main.actions().recent().add(extra); return null; });
        }
        assertThat(recent().files()).hasSize(RecentFiles.MAX).first().isEqualTo(work.resolve("extra10.png"));
        assertThat(recent().files()).doesNotContain(a, b);
        // persisted under the config folder: a fresh read of the settings sees the same list
        assertThat(new RecentFiles(UiSettings.load(), null, p -> {}).files()).isEqualTo(recent().files());
        assertThat(configDir.resolve("gui.properties")).exists();

        Path gone = work.resolve("extra10.png");
        Files.delete(gone);
        chooseMenu("recent.0");
        var notice = window.optionPane();
        assertThat(notice.target().getMessage().toString()).isEqualTo(gone + " is no longer there; removed from Open Recent.");
        ok(notice);
        assertThat(recent().files()).hasSize(RecentFiles.MAX - 1).doesNotContain(gone);
        assertThat(new RecentFiles(UiSettings.load(), null, p -> {}).files()).doesNotContain(gone);

        Path kept = work.resolve("extra9.png");
        assertThat(recent().files().get(0)).isEqualTo(kept);
        int tabsBefore = onEdt(() -> main.tabs().getTabCount());
        chooseMenu("recent.0");
        waitFor("the recent image is open", () -> main.allTabs().stream().anyMatch(t -> t.painting() != null && kept.equals(t.painting().source())), 20);
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(tabsBefore + 1);
    }

    /** The file list a drop of {@code files} carries, as a file manager gives it. */
    static Transferable files(Path... files) {
        List<File> list = new ArrayList<>();
        for (Path p : files) list.add(p.toFile());
        return new Transferable() {
            @Override public DataFlavor[] getTransferDataFlavors() { return new DataFlavor[] {DataFlavor.javaFileListFlavor}; }
            @Override public boolean isDataFlavorSupported(DataFlavor f) { return DataFlavor.javaFileListFlavor.equals(f); }
            @Override public Object getTransferData(DataFlavor f) throws UnsupportedFlavorException {
                if (!isDataFlavorSupported(f)) throw new UnsupportedFlavorException(f);
                return list;
            }
        };
    }

    /** What Swing's drop handling calls on the window's transfer handler once the drop lands. */
    boolean drop(Path... paths) {
        return onEdt(() -> {
            TransferHandler h = main.getTransferHandler();
            TransferHandler.TransferSupport s = new TransferHandler.TransferSupport(main.getRootPane(), files(paths));
            return h.canImport(s) && h.importData(s);
        });
    }

    void dropRefused(Path file, String message) {
        later(() -> {
            TransferHandler h = main.getTransferHandler();
            h.importData(new TransferHandler.TransferSupport(main.getRootPane(), files(file)));
        });
        var pane = window.optionPane();
        assertThat(pane.target().getMessage().toString()).isEqualTo(message);
        ok(pane);
    }

    boolean showing(Path source) {
        return main.allTabs().stream().anyMatch(t -> t.painting() != null && source.equals(t.painting().source()));
    }

    @Test void a_drop_opens_each_kind_of_file() throws Exception {
        Path picture = image("dropped.png", 48, 32);
        assertThat(drop(picture)).isTrue();
        waitFor("the dropped image is open", () -> showing(picture), 20);

        Path folder = Path.of("samples", "astronaut-dabs").toAbsolutePath();
        Path xml = Path.of("samples", "chelsea-strokes", "painting.xml").toAbsolutePath();
        // two at once: two tabs, not one painting replacing the other in the same empty tab
        onEdt(() -> { main.newTab(); return null; });
        assertThat(drop(folder, xml)).isTrue();
        // a stroke painting's source is its folder, however it was named
        waitFor("the stroke folder and the painting.xml are open", () -> showing(folder) && showing(xml.getParent()), 30);
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(3);

        Path chain = work.resolve("fast-chain.xml");
        ChainFiles.write(ChainPresets.load("fast"), chain);
        PaintingTab front = onEdt(main::currentTab);
        assertThat(onEdt(() -> front.history().value().chain())).isNotEqualTo(ChainDraft.of(ChainPresets.load("fast")));
        assertThat(drop(chain)).isTrue();
        assertThat(onEdt(() -> front.history().value().chain())).isEqualTo(ChainDraft.of(ChainPresets.load("fast")));
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(3);

        // an LP capture file opens the capture dialog with its lights on the plot and an output folder beside it
        Path lp = CaptureDialogTest.SET.resolve("lights.lp");
        assertThat(drop(lp)).isTrue();
        window.dialog("captureDialog").requireVisible();
        CaptureDialog capture = onEdt(() -> main.actions().captureDialog());
        waitFor("the LP file's lights are on the plot", () -> capture.plot().lights() != null, 20);
        assertThat(onEdt(() -> capture.plot().lights().count())).isEqualTo(24);
        assertThat(window.dialog("captureDialog").textBox("capture.outDir").text())
                .isEqualTo(CaptureDialogTest.SET.resolve("lights-capture").toString());
        assertThat(CaptureDialogTest.SET.resolve("lights-capture")).as("nothing is written before Capture is pressed").doesNotExist();
        onEdt(() -> { capture.dispose(); return null; });
        Path text = work.resolve("notes.txt");
        Files.writeString(text, "hello");
        dropRefused(text, text + ": not a painting, image, chain or LP file that TRePS opens.");
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(3);
    }

    @Test void the_user_guide_is_rendered_from_the_jar_with_its_images_and_links() throws Exception {
        chooseMenu("menu.userGuide");
        waitFor("the guide is showing", () -> guide() != null && guide().isShowing(), 20);
        GuideViewer viewer = onEdt(this::guide);
        JEditorPane pane = onEdt(viewer::pane);
        HTMLDocument doc = onEdt(() -> (HTMLDocument) pane.getDocument());
        String text = onEdt(() -> doc.getText(0, doc.getLength()));
        assertThat(text).contains("TRePS designer: user guide").contains("Open a painting").doesNotContain("![").doesNotContain("## ");

        List<String> images = new ArrayList<>(), links = new ArrayList<>();
        onEdt(() -> {
            ElementIterator it = new ElementIterator(doc);
            for (Element e = it.first(); e != null; e = it.next()) {
                Object src = e.getAttributes().getAttribute(HTML.Attribute.SRC);
                if (e.getName().equals("img") && src != null) images.add(src.toString());
                Object a = e.getAttributes().getAttribute(HTML.Tag.A);
                if (a instanceof javax.swing.text.AttributeSet set && set.getAttribute(HTML.Attribute.HREF) != null)
                    links.add(set.getAttribute(HTML.Attribute.HREF).toString());
            }
            return null;
        });
        assertThat(images).contains("images/ui-open.png");
        URL base = onEdt(doc::getBase);
        for (String src : images) {
            URL url = new URL(base, src);
            assertThat(ImageIO.read(url)).as(url.toString()).isNotNull();
        }
        assertThat(links).contains("stroke-format.md");

        // what the editor kit's link controller fires for a click on the link, with the URL it resolves
        URL target = new URL(base, "stroke-format.md");
        onEdt(() -> { pane.fireHyperlinkUpdate(new HyperlinkEvent(pane, HyperlinkEvent.EventType.ACTIVATED, target, "stroke-format.md")); return null; });
        assertThat(onEdt(viewer::page)).isEqualTo(target);
        assertThat(onEdt(() -> pane.getDocument().getText(0, pane.getDocument().getLength()))).contains("Stroke-file format, version 1");
        press(new org.assertj.swing.fixture.JButtonFixture(robot, "userGuide.back"));
        assertThat(onEdt(viewer::page).toString()).endsWith("docs/user-guide.md");
        onEdt(() -> { viewer.dispose(); return null; });
    }

    GuideViewer guide() {
        for (java.awt.Window w : java.awt.Window.getWindows()) if (w instanceof GuideViewer g && g.isDisplayable()) return g;
        return null;
    }

    @Test void the_window_reopens_the_last_sessions_tabs_when_asked() throws Exception {
        Path a = image("s1.png", 40, 30), b = image("s2.png", 40, 30);
        chooseMenu("menu.preferences");
        var prefs = window.optionPane();
        javax.swing.JCheckBox box = (javax.swing.JCheckBox) robot.finder().findByName(prefs.target(), "prefs.reopenTabs");
        onEdt(() -> { box.setSelected(true); return null; });
        ok(prefs);
        openImage(a);
        onEdt(() -> { main.newTab(); return null; });
        openImage(b);
        onEdt(() -> { main.closeWindow(); return null; });
        window.cleanUp();

        main = GuiActionRunner.execute(() -> TrepsGui.open(null));
        window = new FrameFixture(robot, main);
        waitFor("both paintings are back", () -> showing(a) && showing(b), 30);
        assertThat(onEdt(() -> main.tabs().getTabCount())).isEqualTo(2);
        // and off again: the next start is empty
        onEdt(() -> { UiSettings s = main.settings(); s.put(Preferences.REOPEN, "false"); s.save(); return null; });
    }
}
