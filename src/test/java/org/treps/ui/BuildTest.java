package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.treps.compose.SurfaceBuilder;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainFiles;

class BuildTest extends GuiTestBase {

    PaintingTab openStrokes(String name, int strokes) {
        Path folder = TestPaintings.strokes(work.resolve(name), 96, 64, strokes);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the stroke painting is open", () -> main.currentTab().painting() != null
                && main.currentTab().painting().source().equals(folder), 20);
        return onEdt(main::currentTab);
    }

    void waitForBuild(PaintingTab tab) {
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
    }

    static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }

    @Test void build_shows_relief_equal_to_the_builder_and_undo_redo_restore_chain_and_preview() throws Exception {
        Path sample = Path.of("samples", "astronaut-dabs").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.button("tool.build"));
        waitForBuild(tab);
        assertThat(onEdt(() -> PreviewImages.isFlat(tab.height()))).isFalse();
        // the GUI calls the builder, so it must give what the builder gives for the same chain
        var expected = SurfaceBuilder.build(PaintingFiles.open(sample), onEdt(() -> tab.history().value().chain().toChain()));
        assertThat(onEdt(tab::height)).isEqualTo(expected.heightMap());
        window.label("timings").requireText(java.util.regex.Pattern.compile("Built in \\d+ ms: .*EdgeDetector.*"));
        ChainDraft chainBefore = onEdt(() -> tab.history().value().chain());
        int[] previewBefore = onEdt(() -> pixels(tab.imagePane().image(PreviewMode.HEIGHT)));

        addFilter("stroke", "Blur");
        press(window.button("tool.build"));
        waitFor("the second build finished", () -> !tab.building() && tab.surface() != null && !tab.surface().heightMap().equals(expected.heightMap()), 60);
        int[] previewAfter = onEdt(() -> pixels(tab.imagePane().image(PreviewMode.HEIGHT)));
        assertThat(Arrays.equals(previewAfter, previewBefore)).isFalse();

        chooseMenu("menu.undo");
        assertThat(onEdt(() -> tab.history().value().chain())).isEqualTo(chainBefore);
        press(window.button("tool.build"));
        waitFor("the undone chain is built", () -> !tab.building() && tab.height().equals(expected.heightMap()), 60);
        assertThat(onEdt(() -> pixels(tab.imagePane().image(PreviewMode.HEIGHT)))).isEqualTo(previewBefore);
        chooseMenu("menu.redo");
        press(window.button("tool.build"));
        waitFor("the redone chain is built", () -> !tab.building() && !tab.height().equals(expected.heightMap()), 60);
        assertThat(onEdt(() -> pixels(tab.imagePane().image(PreviewMode.HEIGHT)))).isEqualTo(previewAfter);
    }

    @Test void save_then_load_gives_the_same_chain_and_clears_the_dirty_marker() {
        PaintingTab tab = openStrokes("dabs", 20);
        addFilter("stroke", "EdgeDetector");
        slide(window.slider("strokeAlpha"), 30);
        ChainDraft edited = onEdt(() -> tab.history().value().chain());
        assertThat(onEdt(tab::dirty)).isTrue();

        Path file = work.resolve("mine.chain.xml");
        chooseMenu("menu.saveChain");
        var chooser = window.fileChooser();
        chooser.setCurrentDirectory(work.toFile());
        fileName(chooser, file.getFileName().toString());
        approve(chooser);
        waitFor("the chain is saved", () -> Files.exists(file) && !tab.dirty(), 10);
        assertThat(ChainFiles.read(file)).isEqualTo(edited.toChain());

        chooseMenu("menu.presetSimple");
        assertThat(onEdt(() -> tab.history().value().chain())).isNotEqualTo(edited);
        onEdt(() -> { main.actions().chains().load(tab, file); return null; });
        assertThat(onEdt(() -> tab.history().value().chain())).isEqualTo(edited);
        assertThat(onEdt(tab::dirty)).isFalse();
    }

    @Test void two_tabs_build_at_once_with_a_live_height_preview() {
        PaintingTab big = openStrokes("many", 3000);
        PaintingTab small = openStrokes("few", 30);
        onEdt(() -> { big.build(s -> {}); small.build(s -> {}); return null; });
        waitFor("both builds finished", () -> big.surface() != null && small.surface() != null, 90);
        assertThat(onEdt(big::liveUpdates)).as("live previews of the big build").isGreaterThanOrEqualTo(1);
        assertThat(onEdt(() -> PreviewImages.isFlat(small.height()))).isFalse();
        assertThat(onEdt(() -> PreviewImages.isFlat(big.height()))).isFalse();
    }

    @Test void cancel_keeps_the_previous_maps_and_says_so() {
        PaintingTab tab = openStrokes("many", 20000);
        onEdt(() -> { tab.build(s -> {}); return null; });
        waitForBuild(tab);
        var before = onEdt(tab::height);
        slide(window.slider("strokeAlpha"), 90);
        onEdt(() -> {
            tab.build(s -> {});
            // pressed right after the start (doClick's default 68 ms press would let this small build finish)
            tab.statusBar().cancelButton().doClick(0);
            return null;
        });
        waitFor("the build stopped", () -> !tab.building(), 30);
        window.label("lastError").requireText(java.util.regex.Pattern.compile("Cancelled: .*previous maps are kept"));
        assertThat(onEdt(tab::height)).isSameAs(before);
    }
}
