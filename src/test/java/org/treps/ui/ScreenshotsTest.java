package org.treps.ui;

import static org.assertj.core.api.Assumptions.assumeThat;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JTree;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;
import org.assertj.swing.timing.Pause;
import org.junit.jupiter.api.Test;
import org.treps.render.viewer.ViewerWindow;

/**
 * Takes the user guide's screenshots of the real window on the main sample. Runs only when
 * {@code treps.screenshots} names the output folder (scripts/screenshots.sh sets it).
 */
class ScreenshotsTest extends GuiTestBase {
    static final String OUT = System.getProperty("treps.screenshots", "");

    @Test void take_the_user_guide_screenshots() throws Exception {
        assumeThat(OUT).as("set -Dtreps.screenshots=FOLDER to take screenshots").isNotEmpty();
        Path out = Path.of(OUT).toAbsolutePath();
        Files.createDirectories(out);
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.setSize(1360, 860); main.setLocation(0, 0); main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 60);
        PaintingTab tab = onEdt(main::currentTab);
        onEdt(() -> { tab.imagePane().zoomToFit(); return null; });
        settle();
        save(capture(main), out.resolve("ui-open.png"));

        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 120);
        onEdt(() -> { tab.showMode(PreviewMode.HEIGHT); return null; });
        settle();
        save(capture(main), out.resolve("ui-main-window.png"));

        JTree tree = window.tree("strokeTree").target();
        int row = onEdt(() -> {
            DefaultMutableTreeNode root = (DefaultMutableTreeNode) tree.getModel().getRoot();
            DefaultMutableTreeNode edge = (DefaultMutableTreeNode) root.getChildAt(1).getChildAt(0);
            return tree.getRowForPath(new TreePath(edge.getPath()));
        });
        editRow(window.tree("strokeTree"), row);
        javax.swing.JComboBox<?> operator = window.comboBox("paramEditor.operator").target();
        onEdt(() -> { operator.showPopup(); return null; });
        settle();
        save(capture(main), out.resolve("ui-filter-tree.png"));
        onEdt(() -> { operator.hidePopup(); tree.cancelEditing(); return null; });

        onEdt(() -> { tab.showMode(PreviewMode.NORMAL); return null; });
        settle();
        save(capture(main), out.resolve("ui-normal-map.png"));

        chooseMenu("menu.viewPhong");
        waitFor("the Phong viewer is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        ViewerWindow viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        Pause.pause(3000);
        save(capture(viewer.frame()), out.resolve("ui-phong-view.png"));
        onEdt(() -> { viewer.close(); return null; });

        chooseMenu("menu.camera");
        CameraCalibrationDialog d = onEdt(() -> main.actions().cameraDialog());
        Path replay = Path.of(ScreenshotsTest.class.getResource("/track/moving/0000.png").toURI()).getParent();
        onEdt(() -> { d.startReplay(replay); return null; });
        waitFor("a face in the replay", () -> d.framePane().current() != null && d.framePane().current().event().detected(), 60);
        settle();
        save(capture(d), out.resolve("ui-camera.png"));
        onEdt(() -> { d.dispose(); return null; });
    }

    /** The capture dialog after a capture of the Cycles photos (scripts/screenshots.sh takes it with the others). */
    @Test void take_the_capture_dialog_screenshot() throws Exception {
        assumeThat(OUT).as("set -Dtreps.screenshots=FOLDER to take screenshots").isNotEmpty();
        Path out = Path.of(OUT).toAbsolutePath();
        Files.createDirectories(out);
        chooseMenu("menu.captureFromPhotos");
        CaptureDialog d = onEdt(() -> main.actions().captureDialog());
        Path set = Path.of("src/test/resources/capture/varnished").toAbsolutePath();
        onEdt(() -> { d.fill(set.resolve("lights.lp"), CaptureDialog.SPHERE_AT, "207.4,48.6,38.4", "0.25", work.resolve("captured")); return null; });
        press(window.dialog("captureDialog").button("capture.run"));
        waitFor("the capture finished", () -> !d.busy() && d.preview().getIcon() != null, 60);
        settle();
        save(capture(d), out.resolve("ui-capture.png"));
    }

    private static void settle() {
        Pause.pause(700);
    }

    private BufferedImage capture(java.awt.Window w) throws Exception {
        Rectangle r = onEdt(() -> new Rectangle(w.getLocationOnScreen(), w.getSize()));
        return new java.awt.Robot().createScreenCapture(r);
    }

    private static void save(BufferedImage img, Path file) throws Exception {
        ImageIO.write(img, "png", file.toFile());
    }
}
