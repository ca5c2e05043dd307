package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** The Lit preview grows while the main sample builds: LiveNormals frames lit on their own thread reach the pane. */
class LiveLitPreviewTest extends GuiTestBase {

    @Test void the_lit_preview_changes_at_least_three_times_during_one_build_of_the_sample() {
        Path sample = Path.of("samples", "astronaut-strokes").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        window.toggleButton("previewLit").click();
        // a first build warms the JIT and the lighting's thread pool: the sample composites its 5,200 strokes in well
        // under a second once its atlas pages are read, and a cold frame can take half of that
        window.button("tool.build").click();
        waitFor("the first build finished", () -> !tab.building() && tab.surface() != null, 120);
        var first = onEdt(tab::surface);
        int before = onEdt(tab::liveLitUpdates);
        window.button("tool.build").click();
        waitFor("the second build finished", () -> !tab.building() && tab.surface() != first, 120);
        assertThat(onEdt(tab::liveLitUpdates) - before).as("lit frames of one build that differed from the one before").isGreaterThanOrEqualTo(3);
        assertThat(onEdt(() -> tab.imagePane().mode())).isEqualTo(PreviewMode.LIT);
    }
}
