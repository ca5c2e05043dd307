package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import javax.imageio.ImageIO;
import javax.swing.JOptionPane;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;
import org.assertj.swing.core.GenericTypeMatcher;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.Test;
import org.treps.filters.Filter;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Param;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.render.viewer.ViewerWindow;

/**
 * The seed's ten monkey tests (report section 5.4.1) through the designer window, as a person would
 * meet them: a refusal is a dialog in plain words and changes nothing, the odd-but-legal cases give a
 * flat surface, and the window stays usable afterwards. The CLI and library side is
 * {@code org.treps.robustness.MonkeyTest}.
 */
class GuiMonkeyTest extends GuiTestBase {

    PaintingTab openStrokes(String name, int strokes) {
        Path folder = TestPaintings.strokes(work.resolve(name), 96, 64, strokes);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null
                && main.currentTab().painting().source().equals(folder), 20);
        return onEdt(main::currentTab);
    }

    void build(PaintingTab tab) {
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
    }

    /** The error dialog now showing, with its message checked to be plain words naming {@code fragments}. */
    JOptionPaneFixture errorDialog(String... fragments) {
        JOptionPaneFixture dialog = window.optionPane(Timeout.timeout(10_000));
        dialog.requireErrorMessage();
        assertThat(dialog.target().getMessage().toString()).contains(fragments).doesNotContain("Exception").doesNotContain("\tat ");
        return dialog;
    }

    boolean anyDialogShowing() {
        return !robot.finder().findAll(new GenericTypeMatcher<JOptionPane>(JOptionPane.class, true) {
            @Override protected boolean isMatching(JOptionPane p) { return true; }
        }).isEmpty();
    }

    static boolean flat(NormalMap n) {
        float[] v = n.data();
        for (int i = 0; i < v.length; i += 3) if (Math.abs(v[i]) > 1e-6 || Math.abs(v[i + 1]) > 1e-6) return false;
        return true;
    }

    ChainDraft chain(PaintingTab tab) { return onEdt(() -> tab.history().value().chain()); }

    @Test void m1_an_invalid_stroke_file_gives_a_plain_dialog_and_no_new_tab() throws Exception {
        Path photo = image("photo.png", 64, 48);
        PaintingTab first = openImage(photo);
        Path folder = TestPaintings.strokes(work.resolve("broken"), 96, 64, 20);
        Path xml = folder.resolve("painting.xml");
        byte[] whole = Files.readAllBytes(xml);
        byte[] half = java.util.Arrays.copyOf(whole, whole.length / 2);
        Files.write(xml, half);
        onEdt(() -> { main.openPainting(folder); return null; });
        ok(errorDialog("painting.xml"));
        waitFor("the failed tab is gone", () -> main.tabs().getTabCount() == 1, 10);
        assertThat(onEdt(main::currentTab)).isSameAs(first);
        assertThat(onEdt(() -> first.painting().source())).isEqualTo(photo);
        assertThat(Files.readAllBytes(xml)).isEqualTo(half);
    }

    @Test void m2_a_stroke_file_without_strokes_builds_a_flat_height_preview() {
        PaintingTab tab = openStrokes("empty", 0);
        assertThat(onEdt(() -> tab.painting().strokeCount())).isZero();
        build(tab);
        assertThat(onEdt(() -> PreviewImages.isFlat(tab.height()))).isTrue();
        assertThat(flat(onEdt(tab::normal))).isTrue();
        assertThat(anyDialogShowing()).isFalse();
    }

    @Test void m3_a_wrong_size_height_map_is_refused_naming_both_sizes() throws Exception {
        // the normal-map variant is MapFilesGuiTest.a_wrong_size_normal_map_is_refused_with_a_dialog_and_nothing_changes
        PaintingTab tab = openStrokes("dabs", 40);
        build(tab);
        HeightMap before = onEdt(tab::height);
        Path wrong = image("wrong_height.png", 50, 40);
        later(() -> main.actions().maps().importHeight(tab, wrong));
        ok(errorDialog("wrong_height.png", "50x40", "96x64"));
        assertThat(onEdt(tab::height)).isSameAs(before);
        assertThat(onEdt(tab::dirty)).isFalse();
    }

    @Test void m4_random_rgb_is_refused_as_not_a_normal_map() throws Exception {
        PaintingTab tab = openStrokes("dabs", 40);
        build(tab);
        NormalMap before = onEdt(tab::normal);
        boolean undoBefore = onEdt(() -> tab.history().canUndo());
        BufferedImage noise = new BufferedImage(96, 64, BufferedImage.TYPE_INT_RGB);
        Random rnd = new Random(4);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 96; x++) noise.setRGB(x, y, rnd.nextInt(1 << 24));
        Path file = work.resolve("noise.png");
        ImageIO.write(noise, "png", file.toFile());
        later(() -> main.actions().maps().importNormal(tab, file));
        ok(errorDialog("noise.png", "not a normal map"));
        assertThat(onEdt(tab::normal)).isSameAs(before);
        assertThat(onEdt(() -> tab.history().canUndo())).isEqualTo(undoBefore);
    }

    @Test void m5_stroke_alpha_zero_builds_a_flat_surface() {
        PaintingTab tab = openStrokes("dabs", 40);
        slide(window.slider("strokeAlpha"), 0);
        assertThat(chain(tab).strokeAlpha()).isZero();
        build(tab);
        assertThat(onEdt(() -> PreviewImages.isFlat(tab.height()))).isTrue();
        assertThat(flat(onEdt(tab::normal))).isTrue();
    }

    @Test void m6_view_as_phong_without_a_surface_opens_a_flat_lit_canvas() {
        PaintingTab tab = openStrokes("unpainted", 0);
        assertThat(onEdt(tab::normal)).isNull();
        chooseMenu("menu.viewPhong");
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        assertThat(flat(onEdt(tab::normal))).isTrue();
        ViewerWindow viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        java.awt.Rectangle r = onEdt(() -> {
            java.awt.Component c = viewer.frame().getComponent(0);
            java.awt.Point p = c.getLocationOnScreen();
            return new java.awt.Rectangle(p.x, p.y, c.getWidth(), c.getHeight());
        });
        // the colour image is random noise, so a lit canvas shows many levels; a blank or failed one shows few
        waitFor("the canvas shows the lit colour", () -> ViewerGuiTest.distinctGreys(ViewerGuiTest.capture(r)) > 8, 30);
        assertThat(anyDialogShowing()).isFalse();
        onEdt(() -> { viewer.close(); return null; });
    }

    @Test void m7_twenty_random_edits_in_both_trees_then_build_completes() {
        PaintingTab tab = openStrokes("dabs", 60);
        Random rnd = new Random(2010);
        // two adds through the robot, the rest through the same handlers the tree's buttons and editors call
        addFilter("stroke", "Blur");
        addFilter("texture", "Emboss");
        List<FilterType<?>> strokeTypes = Filters.all().stream().filter(FilterType::stroke).toList();
        List<FilterType<?>> textureTypes = Filters.all().stream().filter(FilterType::texture).toList();
        for (int edit = 0; edit < 20; edit++) {
            FilterTreePane pane = onEdt(() -> rnd.nextBoolean() ? tab.chainPanes().strokes() : tab.chainPanes().textures());
            List<FilterType<?>> types = pane.side() == ChainDraft.Side.STROKE ? strokeTypes : textureTypes;
            int n = onEdt(() -> pane.entries().size());
            int what = n == 0 ? 0 : rnd.nextInt(4);
            int i = n == 0 ? -1 : rnd.nextInt(n), j = n == 0 ? -1 : rnd.nextInt(n);
            FilterType<?> type = types.get(rnd.nextInt(types.size()));
            long seed = rnd.nextLong();
            onEdt(() -> {
                switch (what) {
                    case 0 -> { pane.select(i); pane.addFilter(type); }
                    case 1 -> changeParam(pane, i, new Random(seed));
                    case 2 -> pane.moveTo(i, j);
                    default -> { pane.select(i); pane.action("toggle").actionPerformed(null); }
                }
                return null;
            });
        }
        assertThat(chain(tab).problem()).isNull();
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 90);
        assertThat(anyDialogShowing()).as("no error dialog").isFalse();
        for (float v : onEdt(tab::height).data()) assertThat(v).isFinite();
        for (float v : onEdt(tab::normal).data()) assertThat(v).isFinite();
    }

    /** Sets one random parameter of filter {@code index} to a random value in its declared range, as the editor would. */
    static void changeParam(FilterTreePane pane, int index, Random rnd) {
        Filter f = pane.entries().get(index).filter();
        List<Param> params = f.type().params();
        if (params.isEmpty()) return;
        int k = rnd.nextInt(params.size());
        Param p = params.get(k);
        Object value = switch (p.kind()) {
            case INT -> (int) p.min() + rnd.nextInt((int) (p.max() - p.min()) + 1);
            case DOUBLE -> p.min() + rnd.nextDouble() * (p.max() - p.min());
            case BOOLEAN -> rnd.nextBoolean();
            case ENUM -> p.enumType().getEnumConstants()[rnd.nextInt(p.enumType().getEnumConstants().length)];
        };
        DefaultMutableTreeNode root = (DefaultMutableTreeNode) pane.tree().getModel().getRoot();
        DefaultMutableTreeNode row = (DefaultMutableTreeNode) root.getChildAt(index).getChildAt(k);
        pane.tree().getModel().valueForPathChanged(new TreePath(row.getPath()), value);
    }

    @Test void m8_camera_calibration_without_a_camera_says_so_and_the_window_lives_on() throws Exception {
        chooseMenu("menu.camera");
        var dialog = window.dialog("cameraDialog");
        // set on the event thread: a keystroke the robot lost while typing "15" left index 1 or 5, whose
        // message never matched; the first start also loads OpenCV's native library, slow on a busy machine
        var index = dialog.spinner("camera.cameraIndex").target();
        onEdt(() -> { index.setValue(15); return null; });
        press(dialog.button("startCamera"));
        waitFor("the no-camera message", () -> main.actions().cameraDialog() != null
                && dialog.label("cameraStats").target().getText().contains("No camera found at index 15"), 60);
        assertThat(anyDialogShowing()).isFalse();
        press(dialog.button("closeCamera"));
        // still usable: open and build a painting
        PaintingTab tab = openImage(image("after.png", 64, 48));
        build(tab);
        assertThat(onEdt(() -> PreviewImages.isFlat(tab.height()))).isFalse();
    }

    @Test void m9_an_empty_chain_saved_and_loaded_back_leaves_both_trees_empty() throws Exception {
        PaintingTab tab = openStrokes("dabs", 20);
        for (String side : new String[] {"stroke", "texture"}) {
            while (!onEdt(() -> (side.equals("stroke") ? tab.chainPanes().strokes() : tab.chainPanes().textures()).entries().isEmpty())) {
                selectRow(window.tree(side + "Tree"), 0);
                press(window.button(side + ".remove"));
            }
        }
        assertThat(chain(tab).strokes()).isEmpty();
        assertThat(chain(tab).textures()).isEmpty();
        Path file = work.resolve("empty.chain.xml");
        assertThat(onEdt(() -> main.actions().chains().save(tab, file))).isTrue();
        // through the action itself: a robot walking a nested submenu misses it on a loaded machine
        onEdt(() -> { main.actions().chains().preset(tab, "Standard"); return null; });
        assertThat(chain(tab).strokes()).isNotEmpty();
        onEdt(() -> { main.actions().chains().load(tab, file); return null; });
        assertThat(chain(tab).strokes()).isEmpty();
        assertThat(chain(tab).textures()).isEmpty();
        assertThat(onEdt(() -> tab.chainPanes().strokes().tree().getRowCount() + tab.chainPanes().textures().tree().getRowCount())).isZero();
        build(tab);
        assertThat(anyDialogShowing()).isFalse();
    }

    @Test void m10_an_invalid_chain_file_is_refused_naming_the_problem_and_the_chain_stays() throws Exception {
        PaintingTab tab = openStrokes("dabs", 20);
        ChainDraft before = chain(tab);
        Path file = work.resolve("sharpen.chain.xml");
        Files.writeString(file, "<chain version=\"1\"><strokes><filter name=\"Sharpen\"/></strokes></chain>");
        later(() -> main.actions().chains().load(tab, file));
        ok(errorDialog("sharpen.chain.xml", "unknown filter 'Sharpen'"));
        assertThat(chain(tab)).isEqualTo(before);
        assertThat(onEdt(() -> tab.history().canUndo())).isFalse();
        assertThat(onEdt(tab::dirty)).isFalse();
    }
}
