package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The Lit preview shows the surface while the main sample builds: LiveNormals frames lit on their own thread
 * reach the pane before the build ends.
 *
 * <p>How many frames a build shows depends on how fast this machine lights one against how fast it composites
 * (frames at least 100 ms apart and at most half the time, dropped while one is in the works), so the test does
 * not count them: at load 12 on two cores a build showed 2 where an idle machine shows 5 or more, and a "three
 * or more" check failed. The rate is a speed figure (LiveViewBenchmark, docs/performance.md). What holds on any
 * machine is checked here: the first canvas offered is always lit (nothing is in the works yet), and the
 * worker is joined before the build hands back its maps, so that frame reaches the pane while the tab is
 * still building ({@link PaintingTab#liveLit} ignores frames after the end).
 */
class LiveLitPreviewTest extends GuiTestBase {

    @Test void the_lit_preview_shows_live_frames_during_a_build_of_the_sample() {
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.toggleButton("previewLit"));
        int before = onEdt(tab::liveLitUpdates);
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 120);
        assertThat(onEdt(tab::liveLitUpdates) - before).as("lit frames shown during the build").isGreaterThanOrEqualTo(1);
        assertThat(onEdt(() -> tab.imagePane().mode())).isEqualTo(PreviewMode.LIT);
    }
}
