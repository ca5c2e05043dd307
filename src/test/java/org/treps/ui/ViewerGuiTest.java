package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.treps.render.viewer.ViewerWindow;

class ViewerGuiTest extends GuiTestBase {

    @Test void build_and_view_opens_a_lit_canvas_in_one_click() {
        Path folder = TestPaintings.strokes(work.resolve("dabs"), 96, 64, 40);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null, 20);
        PaintingTab tab = onEdt(main::currentTab);
        assertThat(onEdt(tab::normal)).isNull();

        press(window.button("tool.buildView"));
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        assertThat(onEdt(tab::normal)).isNotNull();
        ViewerWindow viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        assertThat(viewer.frame().getTitle()).contains("dabs").contains("Phong");
        // what is on the screen: Java 3D draws into the window, so capture it as a person would see it
        java.awt.Rectangle r = onEdt(() -> {
            java.awt.Component c = viewer.frame().getComponent(0);
            java.awt.Point p = c.getLocationOnScreen();
            return new java.awt.Rectangle(p.x, p.y, c.getWidth(), c.getHeight());
        });
        waitFor("the canvas shows lit paint", () -> distinctGreys(capture(r)) > 8, 30);
        onEdt(() -> { viewer.close(); return null; });
    }

    @Test void kiosk_goes_full_screen_and_sweeps_the_light_without_a_camera() {
        Path folder = TestPaintings.strokes(work.resolve("dabs"), 96, 64, 40);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null, 20);
        chooseMenu("menu.kiosk");
        waitFor("the kiosk is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        ViewerWindow kiosk = onEdt(() -> main.actions().viewers().openWindows().get(0));
        java.awt.Rectangle screen = onEdt(() -> kiosk.frame().getGraphicsConfiguration().getBounds());
        assertThat(onEdt(() -> kiosk.frame().getSize())).isEqualTo(screen.getSize());
        // this machine has no camera, so the tracker stops and the light must sweep instead
        waitFor("the fallback light sweep", () -> main.actions().viewers().sweeping(), 30);
        onEdt(() -> { kiosk.close(); return null; });
    }

    /** Issue 14: a viewer opened from the tab shows the surface growing while the tab builds again, then the finished maps. */
    @Test void an_open_viewer_grows_with_the_next_build() {
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.button("tool.buildView"));
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 120);
        waitFor("the first build finished", () -> !tab.building() && tab.surface() != null, 120);
        assertThat(onEdt(() -> tab.liveViewers().any())).isTrue();
        assertThat(onEdt(tab::showsLit)).as("the Lit preview is not showing: the frames are the viewer's").isFalse();
        var first = onEdt(tab::surface);
        int before = onEdt(() -> tab.liveViewers().handed());
        press(window.button("tool.build"));
        waitFor("the second build finished", () -> !tab.building() && tab.surface() != first, 120);
        // two live frames (LiveNormals always lights the first canvas and the first at half the strokes, and is joined
        // before the build hands back its maps) and then the finished maps, on any machine (see LiveLitPreviewTest);
        // further frames on top are a speed figure (LiveViewerPairs, docs/performance.md)
        assertThat(onEdt(() -> tab.liveViewers().handed()) - before).as("maps handed to the open viewer during one build").isGreaterThanOrEqualTo(3);
        ViewerWindow viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        onEdt(() -> { viewer.close(); return null; });
        waitFor("the closed viewer is forgotten", () -> !tab.liveViewers().any(), 10);
    }

    /** Issue 26: the viewer's F5 from the designer, with the snapshot named like the tab's image: a dialog, and the image unchanged. */
    @Test void f5_in_a_viewer_onto_the_tabs_image_is_refused_with_a_dialog() throws Exception {
        Path art = work.resolve("art.png");
        org.treps.io.ImageFiles.writePng(org.treps.compose.SyntheticPaintings.generate(64, 48, 20, 12, 3).colour(), art);
        byte[] before = java.nio.file.Files.readAllBytes(art);
        onEdt(() -> { main.openPainting(art); return null; });
        waitFor("the image is open", () -> main.currentTab().painting() != null, 20);
        press(window.button("tool.buildView"));
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        ViewerWindow viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        viewer.controls().setStateFile(work.resolve("art.json"));
        later(viewer.controls()::saveState);
        org.assertj.swing.fixture.JOptionPaneFixture dialog = window.optionPane(org.assertj.swing.timing.Timeout.timeout(10_000));
        dialog.requireErrorMessage();
        assertThat(dialog.target().getMessage().toString()).contains("art.png").contains("refusing to overwrite an input");
        ok(dialog);
        assertThat(java.nio.file.Files.readAllBytes(art)).isEqualTo(before);
        assertThat(work.resolve("art.json")).doesNotExist();
        onEdt(() -> { viewer.close(); return null; });
    }

    static BufferedImage capture(java.awt.Rectangle r) {
        try {
            return new java.awt.Robot().createScreenCapture(r);
        } catch (java.awt.AWTException e) {
            throw new IllegalStateException(e);
        }
    }

    static int distinctGreys(BufferedImage img) {
        java.util.Set<Integer> seen = new java.util.HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 2)
            for (int x = 0; x < img.getWidth(); x += 2) {
                int p = img.getRGB(x, y);
                seen.add((((p >> 16) & 255) + ((p >> 8) & 255) + (p & 255)) / 3);
            }
        return seen.size();
    }
}
