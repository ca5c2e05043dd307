package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The Lit preview shows the surface growing while the main sample builds: LiveNormals frames lit on their own
 * thread reach the pane before the build ends, then the preview of the finished maps.
 *
 * <p>The count does not depend on this machine's speed. Of the canvases the compositor offers every 300 strokes,
 * LiveNormals always lights two (the first, and the first at half the strokes: a milestone waits for a frame in the
 * works instead of being dropped), the worker is joined before the build hands back its maps, so both reach the pane
 * while the tab is still building ({@link PaintingTab#liveLit} ignores frames after the end), and the finished
 * surface's render follows. Further frames (every ~100 ms while the strokes land) come on top where the machine
 * leaves time for them; the rate is a speed figure (LiveViewPairs, docs/performance.md).
 */
class LiveLitPreviewTest extends GuiTestBase {

    @Test void the_lit_preview_changes_at_least_three_times_during_a_build_of_the_sample() {
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        // shadows off: this test counts the live frames, and the finished surface's pictures (a reduced one, then the
        // full one: ProgressiveLitPreviewTest) are the same kind either way
        javax.swing.JToggleButton shadows = window.toggleButton("previewShadows").target();
        onEdt(() -> { shadows.doClick(0); return null; });
        assertThat(onEdt(tab::previewShadows)).isFalse();
        press(window.toggleButton("previewLit"));
        int shownBefore = onEdt(tab::litPicturesShown), liveBefore = onEdt(tab::liveLitUpdates);
        int rendersBefore = onEdt(() -> tab.litPreview().renders());
        press(window.button("tool.build"));
        waitFor("the build finished and the Lit preview shows the finished surface", () -> !tab.building() && tab.surface() != null
                && tab.litPreview().renders() > rendersBefore && tab.imagePane().image(PreviewMode.LIT) != null, 120);
        assertThat(onEdt(tab::liveLitUpdates) - liveBefore).as("live frames that changed the Lit preview").isGreaterThanOrEqualTo(2);
        assertThat(onEdt(tab::litPicturesShown) - shownBefore).as("pictures the Lit preview showed during one build").isGreaterThanOrEqualTo(3);
        assertThat(onEdt(() -> tab.imagePane().mode())).isEqualTo(PreviewMode.LIT);
    }
}
