package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.reference.ReferenceRenderer;

/** The lit preview's inspection-mode box and strength spinner relight the preview with the CPU reference. */
class LitModeTest extends GuiTestBase {
    @Test void theModeBoxRelightsThePreview() throws Exception {
        Path sample = Path.of("samples", "astronaut-dabs").toAbsolutePath();
        onEdt(() -> { main.openPainting(sample); return null; });
        waitFor("the sample is open", () -> main.currentTab().painting() != null, 30);
        PaintingTab tab = onEdt(main::currentTab);
        press(window.button("tool.build"));
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
        press(window.toggleButton("previewShadows"));   // off: the plain reference, no height field
        press(window.toggleButton("previewLit"));
        waitFor("the lit preview", () -> tab.litPreview().showsFull(), 30);

        select(window.comboBox("litMode"), RenderMode.Kind.DIFFUSE_GAIN.toString());
        // the pane keeps the default-mode picture until the new one replaces it: wait for that one
        waitFor("the diffuse-gain preview", () -> tab.litMode().kind() == RenderMode.Kind.DIFFUSE_GAIN && tab.litPreview().showsFull(), 30);
        RgbaImage colour = onEdt(() -> tab.painting().colour());
        var normal = onEdt(tab::normal);
        RgbaImage expected = ReferenceRenderer.render(colour, normal, Shading.PHONG, Lighting.defaults().withMode(onEdt(tab::litMode)));
        var shown = onEdt(() -> tab.imagePane().image(PreviewMode.LIT));
        assertThat(shown.getRGB(0, 0, shown.getWidth(), shown.getHeight(), null, 0, shown.getWidth())).isEqualTo(expected.pixels());

        setSpinner(window.spinner("litAmount"), 6.0);
        waitFor("gain 6", () -> tab.litMode().gain() == 6.0 && tab.litPreview().showsFull(), 30);
    }
}
