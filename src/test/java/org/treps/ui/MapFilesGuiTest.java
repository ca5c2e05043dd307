package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.Test;
import org.treps.model.YAxis;

class MapFilesGuiTest extends GuiTestBase {

    @Test void export_a_16_bit_height_map_and_a_normal_map_through_the_choosers() throws Exception {
        builtStrokes();
        Path height = work.resolve("out").resolve("dabs_height16.png");
        java.nio.file.Files.createDirectories(height.getParent());
        chooseMenu("menu.exportHeight16");
        var chooser = window.fileChooser(Timeout.timeout(10_000));
        chooser.setCurrentDirectory(height.getParent().toFile());
        fileName(chooser, height.getFileName().toString());
        approve(chooser);
        waitFor("the height map is written", () -> exists(height), 10);
        BufferedImage h = ImageIO.read(height.toFile());
        assertThat(h.getWidth()).isEqualTo(96);
        assertThat(h.getHeight()).isEqualTo(64);
        assertThat(h.getColorModel().getComponentSize(0)).isEqualTo(16);

        Path normal = height.resolveSibling("dabs_normal_gl.png");
        chooseMenu("menu.exportNormalGl");
        chooser = window.fileChooser(Timeout.timeout(10_000));
        chooser.setCurrentDirectory(normal.getParent().toFile());
        fileName(chooser, normal.getFileName().toString());
        approve(chooser);
        waitFor("the normal map is written", () -> exists(normal), 10);
        BufferedImage n = ImageIO.read(normal.toFile());
        assertThat(new int[] {n.getWidth(), n.getHeight()}).containsExactly(96, 64);
    }

    @Test void a_wrong_size_normal_map_is_refused_with_a_dialog_and_nothing_changes() throws Exception {
        PaintingTab tab = builtStrokes();
        var normalBefore = onEdt(tab::normal);
        boolean undoBefore = onEdt(() -> tab.history().canUndo());
        Path wrong = image("wrong_normal.png", 50, 40);
        later(() -> main.actions().maps().importNormal(tab, wrong));
        JOptionPaneFixture dialog = window.optionPane(Timeout.timeout(10_000));
        dialog.requireErrorMessage();
        assertThat(dialog.target().getMessage().toString()).contains("wrong_normal.png").contains("50x40").contains("96x64");
        ok(dialog);
        assertThat(onEdt(tab::normal)).isSameAs(normalBefore);
        assertThat(onEdt(() -> tab.history().canUndo())).isEqualTo(undoBefore);
        assertThat(onEdt(tab::dirty)).isFalse();
    }

    @Test void a_good_normal_map_import_is_undoable() throws Exception {
        PaintingTab tab = builtStrokes();
        var built = onEdt(tab::normal);
        Path file = work.resolve("good_normal_gl.png");
        assertThat(onEdt(() -> main.actions().maps().exportNormal(tab, file, YAxis.UP))).isTrue();
        addFilter("stroke", "Invert");
        assertThat(onEdt(() -> main.actions().maps().importNormal(tab, file))).isTrue();
        assertThat(onEdt(tab::normal)).isNotSameAs(built);
        assertThat(onEdt(() -> tab.imagePane().mode())).isEqualTo(PreviewMode.NORMAL);
        chooseMenu("menu.undo");
        assertThat(onEdt(tab::normal)).isSameAs(built);
    }

    @Test void a_second_tab_holds_an_image_next_to_the_stroke_painting() throws Exception {
        builtStrokes();
        Path img = image("photo.png", 120, 80);
        chooseMenu("menu.newTab");
        chooseMenu("menu.openImage");
        var chooser = window.fileChooser(Timeout.timeout(10_000));
        chooser.selectFile(img.toFile());
        approve(chooser);
        waitFor("the image opened in the second tab", () -> main.tabs().getTabCount() == 2 && main.currentTab().painting() != null, 20);
        window.tabbedPane("tabs").requireTabTitles("dabs", "photo");
        PaintingTab second = onEdt(main::currentTab);
        assertThat(onEdt(() -> second.history().value().chain().toChain().hasStrokeFilters())).isFalse();
        press(window.button("tool.build"));
        waitFor("the image is built", () -> second.surface() != null, 30);
        assertThat(onEdt(() -> second.height().width())).isEqualTo(120);
    }

    /** Exports onto the colour image, an atlas page, an imported map or the loaded chain file: a dialog, and the file is unchanged. */
    @Test void exports_onto_the_tabs_inputs_are_refused_and_leave_them_unchanged() throws Exception {
        PaintingTab tab = builtStrokes();
        Path folder = work.resolve("dabs");
        Path imported = work.resolve("imported_normal_gl.png");
        assertThat(onEdt(() -> main.actions().maps().exportNormal(tab, imported, YAxis.UP))).isTrue();
        assertThat(onEdt(() -> main.actions().maps().importNormal(tab, imported))).isTrue();
        Path chain = work.resolve("loaded.chain.xml");
        org.treps.io.chain.ChainFiles.write(org.treps.io.chain.ChainPresets.load("fast"), chain);
        onEdt(() -> { main.actions().chains().load(tab, chain); return null; });
        for (Path target : new Path[] {folder.resolve("painting.png"), folder.resolve("strokes-0.png"), imported, chain}) {
            byte[] before = java.nio.file.Files.readAllBytes(target);
            boolean[] done = new boolean[1];
            later(() -> done[0] = main.actions().maps().exportHeight(tab, target, 16));
            JOptionPaneFixture dialog = window.optionPane(Timeout.timeout(10_000));
            dialog.requireErrorMessage();
            assertThat(dialog.target().getMessage().toString()).as(target.toString()).contains("refusing to overwrite an input")
                    .contains(target.getFileName().toString());
            ok(dialog);
            assertThat(java.nio.file.Files.readAllBytes(target)).as(target.toString()).isEqualTo(before);
        }
        // saving the chain over the file it was loaded from is what "save" means, and stays allowed
        assertThat(onEdt(() -> main.actions().chains().save(tab, chain))).isTrue();
    }

    /** Export mesh through the chooser and its size fields: an STL of the width typed in, closed (the io tests check the rest). */
    @Test void export_a_mesh_through_the_chooser() throws Exception {
        builtStrokes();
        Path stl = work.resolve("out").resolve("dabs.stl");
        java.nio.file.Files.createDirectories(stl.getParent());
        chooseMenu("menu.exportMesh");
        var chooser = window.fileChooser(Timeout.timeout(10_000));
        setSpinner(new org.assertj.swing.fixture.JSpinnerFixture(window.robot(), "mesh.width"), 96);
        chooser.setCurrentDirectory(stl.getParent().toFile());
        // the spinners beside the list are text fields too, so the name goes in through the chooser itself
        var target = chooser.target();
        onEdt(() -> { target.setSelectedFile(stl.toFile()); return null; });
        approve(chooser);
        waitFor("the mesh is written", () -> exists(stl), 60);
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(java.nio.file.Files.readAllBytes(stl)).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        int triangles = b.getInt(80);
        assertThat(b.capacity()).isEqualTo(84 + 50 * triangles);
        float maxX = 0;
        for (int t = 0; t < triangles; t++)
            for (int k = 0; k < 3; k++) maxX = Math.max(maxX, b.getFloat(84 + 50 * t + 12 + 12 * k));
        assertThat(maxX).isEqualTo(96f);
    }

    @Test void the_normal_map_chooser_writes_16_bits_when_ticked() throws Exception {
        builtStrokes();
        Path normal = work.resolve("out").resolve("dabs16_normal_gl.png");
        java.nio.file.Files.createDirectories(normal.getParent());
        chooseMenu("menu.exportNormalGl");
        var chooser = window.fileChooser(Timeout.timeout(10_000));
        var sixteen = new org.assertj.swing.fixture.JCheckBoxFixture(window.robot(), "export.normal16");
        if (!onEdt(sixteen.target()::isSelected)) press(sixteen);
        assertThat(onEdt(sixteen.target()::isSelected)).isTrue();
        chooser.setCurrentDirectory(normal.getParent().toFile());
        var target = chooser.target();
        onEdt(() -> { target.setSelectedFile(normal.toFile()); return null; });
        approve(chooser);
        waitFor("the normal map is written", () -> exists(normal), 10);
        BufferedImage n = ImageIO.read(normal.toFile());
        assertThat(n.getColorModel().getComponentSize()).containsExactly(16, 16, 16);
    }
}
