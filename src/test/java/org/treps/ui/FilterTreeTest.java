package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import javax.swing.JTree;
import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.TreePath;
import org.assertj.swing.fixture.JTreeFixture;
import org.junit.jupiter.api.Test;
import org.treps.filters.DifferenceOfGaussians;
import org.treps.filters.EdgeDetector;
import org.treps.filters.Filter;

class FilterTreeTest extends GuiTestBase {

    /** The small pointillist sample: 1,475 strokes on 320x240. */
    PaintingTab openStrokes() {
        Path folder = Path.of("samples", "astronaut-dabs").toAbsolutePath();
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null, 20);
        return onEdt(main::currentTab);
    }

    ChainDraft chain(PaintingTab tab) { return onEdt(() -> tab.history().value().chain()); }

    int row(JTree tree, int filter, int param) {
        return onEdt(() -> {
            DefaultMutableTreeNode root = (DefaultMutableTreeNode) tree.getModel().getRoot();
            DefaultMutableTreeNode f = (DefaultMutableTreeNode) root.getChildAt(filter);
            DefaultMutableTreeNode n = param < 0 ? f : (DefaultMutableTreeNode) f.getChildAt(param);
            return tree.getRowForPath(new TreePath(n.getPath()));
        });
    }

    @Test void add_edit_reorder_undo_redo_through_the_tree() {
        PaintingTab tab = openStrokes();
        ChainDraft before = chain(tab);
        assertThat(before.strokes()).extracting(e -> e.filter().name()).containsExactly("Grayscale", "EdgeDetector", "PaintBuildup");

        addFilter("stroke", "EdgeDetector");
        assertThat(chain(tab).strokes()).hasSize(4);
        assertThat(chain(tab).strokes().get(3).filter()).isEqualTo(new EdgeDetector());
        javax.swing.JMenuItem undo = window.menuItem("menu.undo").target();
        assertThat(onEdt(undo::getText)).isEqualTo("Undo add EdgeDetector");
        window.tabbedPane("tabs").requireTitle("astronaut-dabs *", org.assertj.swing.data.Index.atIndex(0));

        JTreeFixture tree = window.tree("strokeTree");
        editRow(tree, row(tree.target(), 3, 0));
        select(window.comboBox("paramEditor.operator"), "prewitt");
        Filter edited = chain(tab).strokes().get(3).filter();
        assertThat(edited).isEqualTo(new EdgeDetector(EdgeDetector.Operator.PREWITT, EdgeDetector.Normalisation.MAXIMUM));
        assertThat(onEdt(() -> tree.target().isEditing())).isFalse();

        tree.drag(row(tree.target(), 3, -1));
        tree.drop(row(tree.target(), 0, -1));
        // the drop goes through the X server's drag and drop, which may hand it to the tree after the robot is idle
        waitFor("the dragged filter is first", () -> chain(tab).strokes().size() == 4
                && chain(tab).strokes().get(0).filter().equals(edited), 10);
        assertThat(chain(tab).strokes()).extracting(e -> e.filter().name())
                .containsExactly("EdgeDetector", "Grayscale", "EdgeDetector", "PaintBuildup");
        assertThat(chain(tab).strokes().get(0).filter()).isEqualTo(edited);
        ChainDraft after = chain(tab);

        for (int i = 0; i < 3; i++) chooseMenu("menu.undo");
        assertThat(chain(tab)).isEqualTo(before);
        assertThat(onEdt(tab::dirty)).isFalse();
        window.tabbedPane("tabs").requireTitle("astronaut-dabs", org.assertj.swing.data.Index.atIndex(0));
        for (int i = 0; i < 3; i++) chooseMenu("menu.redo");
        assertThat(chain(tab)).isEqualTo(after);
        assertThat(onEdt(() -> tree.target().getRowCount())).isGreaterThan(4);
    }

    @Test void switching_a_filter_off_keeps_it_but_leaves_it_out_of_the_chain() {
        PaintingTab tab = openStrokes();
        JTreeFixture tree = window.tree("strokeTree");
        selectRow(tree, row(tree.target(), 1, -1));
        press(window.button("stroke.toggle"));
        assertThat(chain(tab).strokes().get(1).enabled()).isFalse();
        assertThat(onEdt(() -> chain(tab).toChain().enabledOnly().strokeFilters())).extracting(Filter::name).containsExactly("Grayscale", "PaintBuildup");
        assertThat(onEdt(() -> chain(tab).toChain().strokeEnabled(1))).isFalse();
        press(window.button("stroke.remove"));
        assertThat(chain(tab).strokes()).hasSize(2);
        press(window.button("stroke.duplicate"));
        assertThat(chain(tab).strokes()).extracting(e -> e.filter().name()).containsExactly("Grayscale", "PaintBuildup", "PaintBuildup");
        press(window.button("stroke.up"));
        assertThat(onEdt(() -> tab.chainPanes().strokes().selectedIndex())).isEqualTo(1);
    }

    @Test void a_switched_off_filter_survives_save_and_load_switched_off_and_the_build_skips_it() throws Exception {
        PaintingTab tab = openStrokes();
        JTreeFixture tree = window.tree("strokeTree");
        selectRow(tree, row(tree.target(), 1, -1));
        press(window.button("stroke.toggle"));
        ChainDraft off = chain(tab);
        java.nio.file.Path file = work.resolve("off.chain.xml");
        assertThat(onEdt(() -> main.actions().chains().save(tab, file))).isTrue();
        assertThat(java.nio.file.Files.readString(file)).contains("name=\"EdgeDetector\" enabled=\"false\"");
        chooseMenu("menu.presetSimple");
        onEdt(() -> { main.actions().chains().load(tab, file); return null; });
        assertThat(chain(tab)).isEqualTo(off);
        assertThat(chain(tab).strokes()).extracting(ChainDraft.Entry::enabled).containsExactly(true, false, true);
        assertThat(onEdt(() -> tree.target().getPathForRow(row(tree.target(), 1, -1)).getLastPathComponent().toString())).endsWith("(off)");
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
        var without = org.treps.compose.SurfaceBuilder.build(tab.painting(), new org.treps.filters.FilterChain(
                java.util.List.of(new org.treps.filters.Grayscale(), new org.treps.filters.PaintBuildup()), off.toChain().textureFilters(), off.strokeAlpha()));
        assertThat(onEdt(tab::height)).isEqualTo(without.heightMap());
    }

    @Test void a_value_the_filter_refuses_changes_nothing_and_says_why() {
        PaintingTab tab = openStrokes();
        addFilter("stroke", "DifferenceOfGaussians");
        ChainDraft before = chain(tab);
        JTreeFixture tree = window.tree("strokeTree");
        editRow(tree, row(tree.target(), 3, 0)); // sigmaSmall 1.0, sigmaLarge 2.0
        setSpinner(window.spinner("paramEditor.sigmaSmall"), 3.0);
        onEdt(() -> tree.target().stopEditing());
        assertThat(chain(tab)).isEqualTo(before);
        assertThat(chain(tab).strokes().get(3).filter()).isEqualTo(DifferenceOfGaussians.TYPE.defaults());
        window.label("lastError").requireText(java.util.regex.Pattern.compile(".*DifferenceOfGaussians.*"));
    }

    @Test void the_stroke_alpha_slider_is_one_undoable_edit() {
        PaintingTab tab = openStrokes();
        double start = chain(tab).strokeAlpha();
        slide(window.slider("strokeAlpha"), 20);
        assertThat(chain(tab).strokeAlpha()).isEqualTo(0.2);
        chooseMenu("menu.undo");
        assertThat(chain(tab).strokeAlpha()).isEqualTo(start);
        assertThat(window.slider("strokeAlpha").target().getValue()).isEqualTo((int) Math.round(start * 100));
    }

    @Test void the_right_click_menu_offers_the_same_actions() {
        PaintingTab tab = openStrokes();
        JTreeFixture tree = window.tree("texture" + "Tree");
        // the right button's press as the tree's listener receives it (the popup trigger on X11), posted on the event
        // thread, and the item pressed through itself: the robot's right click and its click into the pop-up were lost
        // under load like its other clicks
        int r = row(tree.target(), 0, -1);
        onEdt(() -> {
            JTree t = tree.target();
            java.awt.Rectangle at = t.getRowBounds(r);
            t.dispatchEvent(new java.awt.event.MouseEvent(t, java.awt.event.MouseEvent.MOUSE_PRESSED, System.currentTimeMillis(),
                    java.awt.event.InputEvent.BUTTON3_DOWN_MASK, at.x + at.width / 2, at.y + at.height / 2, 1, true, java.awt.event.MouseEvent.BUTTON3));
            return null;
        });
        var duplicate = new org.assertj.swing.core.GenericTypeMatcher<javax.swing.JMenuItem>(javax.swing.JMenuItem.class, true) {
            @Override protected boolean isMatching(javax.swing.JMenuItem item) {
                return "Duplicate".equals(item.getText()) && javax.swing.SwingUtilities.getAncestorNamed("filterPopup", item) != null;
            }
        };
        waitFor("the pop-up menu offers Duplicate", () -> robot.finder().findAll(duplicate).size() == 1, 10);
        javax.swing.JMenuItem item = robot.finder().find(duplicate);
        onEdt(() -> {
            item.doClick(0);
            javax.swing.MenuSelectionManager.defaultManager().clearSelectedPath();
            return null;
        });
        waitFor("the pop-up menu is closed", () -> !item.isShowing(), 10);
        // a second NormalMap is refused by the chain, so the tree stays as it was and says why
        assertThat(chain(tab).textures()).hasSize(1);
        window.label("lastError").requireText(java.util.regex.Pattern.compile(".*NormalMap.*"));
    }
}
