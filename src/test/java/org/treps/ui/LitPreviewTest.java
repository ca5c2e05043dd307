package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.treps.compose.relief.ReliefDepth;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.HorizonRenderer;
import org.treps.render.reference.ReferenceRenderer;

/** The Lit preview casts the relief's shadows and occlusion, and the Shadows button takes them away. */
class LitPreviewTest extends GuiTestBase {
    @Test void theShadowsButtonSwitchesTheLitPreviewsRelief() {
        Path folder = TestPaintings.strokes(work.resolve("p"), 96, 64, 300);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the painting is open", () -> main.currentTab().painting() != null, 20);
        PaintingTab tab = onEdt(main::currentTab);
        onEdt(() -> { tab.build(s -> {}); return null; });
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);

        press(window.toggleButton("previewLit"));
        waitFor("the lit preview", () -> tab.imagePane().image(PreviewMode.LIT) != null, 60);
        RgbaImage colour = onEdt(() -> tab.painting().colour());
        double depth = onEdt(() -> ReliefDepth.of(tab.history().value().chain().toChain()));
        // the preview's fast path (horizon-map shadows; HorizonRendererTest holds it to the ray-marched reference)
        RgbaImage withRelief = HorizonRenderer.render(colour, onEdt(tab::normal), ReliefMaps.bake(onEdt(tab::height), depth), Relief.DEFAULT,
                Shading.PHONG, Lighting.defaults(), new CancelToken());
        assertThat(pixels(onEdt(() -> tab.imagePane().image(PreviewMode.LIT)))).isEqualTo(withRelief.pixels());

        press(window.toggleButton("previewShadows"));
        RgbaImage plain = ReferenceRenderer.render(colour, onEdt(tab::normal), Shading.PHONG, Lighting.defaults());
        assertThat(plain.pixels()).isNotEqualTo(withRelief.pixels());
        waitFor("the preview without shadows", () -> {
            BufferedImage b = tab.imagePane().image(PreviewMode.LIT);
            return b != null && java.util.Arrays.equals(pixels(b), plain.pixels());
        }, 60);
    }

    private static int[] pixels(BufferedImage b) {
        int[] px = b.getRGB(0, 0, b.getWidth(), b.getHeight(), null, 0, b.getWidth());
        for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
        return px;
    }
}
