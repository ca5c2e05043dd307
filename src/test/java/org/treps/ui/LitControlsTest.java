package org.treps.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JSlider;
import javax.swing.JTextField;
import org.junit.jupiter.api.Test;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.io.ImageFiles;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.Varnish;
import org.treps.render.reference.ReferenceRenderer;

/**
 * The Lit bar's varnish sliders and colour choice: each relights the Lit preview with the CPU reference, and the
 * composited colour replaces painting.png in the previews, the viewers' lighting and the colour export. The
 * controls are set on the event thread as a drag or a click would (the robot's drags and clicks were lost under
 * load elsewhere in these tests); what is under test is what they do.
 */
class LitControlsTest extends GuiTestBase {

    private PaintingTab builtPainting(int alpha) {
        Path folder = TestPaintings.strokes(work.resolve("thin"), 96, 64, 200, alpha);
        onEdt(() -> { main.openPainting(folder); return null; });
        waitFor("the painting is open", () -> main.currentTab().painting() != null, 20);
        PaintingTab tab = onEdt(main::currentTab);
        onEdt(() -> { tab.build(s -> {}); return null; });
        waitFor("the build finished", () -> !tab.building() && tab.surface() != null, 60);
        press(window.toggleButton("previewShadows"));   // off: the plain reference, no height field
        press(window.toggleButton("previewLit"));
        return tab;
    }

    @Test void theVarnishSlidersRelightTheLitPreview() {
        PaintingTab tab = builtPainting(0xff);
        RgbaImage colour = onEdt(() -> tab.painting().colour());
        var normals = onEdt(tab::normal);
        waitForLit(tab, ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults()));

        JSlider gloss = (JSlider) window.slider("varnishGloss").target();
        onEdt(() -> { gloss.setValue(100); return null; });
        Varnish coat = Varnish.NONE.withGloss(1);
        assertThat(onEdt(() -> tab.litLighting().varnish())).isEqualTo(coat);
        RgbaImage coated = ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults().withVarnish(coat));
        assertThat(coated).as("the coat shows").isNotEqualTo(ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults()));
        waitForLit(tab, coated);

        JSlider roughness = (JSlider) window.slider("varnishRoughness").target();
        onEdt(() -> { roughness.setValue(20); return null; });
        Varnish duller = coat.withRoughness(0.2);
        assertThat(onEdt(() -> tab.litLighting().varnish())).isEqualTo(duller);
        waitForLit(tab, ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults().withVarnish(duller)));

        // a viewer opened from the tab starts with the lit bar's lighting
        onEdt(() -> { main.actions().viewers().view(tab, Shading.PHONG); return null; });
        waitFor("a viewer window is showing", () -> main.actions().viewers().openWindows().stream().anyMatch(w -> w.frame().isShowing()), 60);
        var viewer = onEdt(() -> main.actions().viewers().openWindows().get(0));
        assertThat(viewer.viewer().userLighting()).isEqualTo(Lighting.defaults().withVarnish(duller));
        onEdt(() -> { viewer.close(); return null; });

        onEdt(() -> { gloss.setValue(0); return null; });
        waitForLit(tab, ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults().withVarnish(duller.withGloss(0))));
    }

    @Test void theCompositedColourReplacesPaintingPngUntilUnticked() throws Exception {
        PaintingTab tab = builtPainting(0x80);
        Painting painting = onEdt(tab::painting);
        var normals = onEdt(tab::normal);
        assertThat(onEdt(() -> main.actions().get("exportColour").isEnabled())).isFalse();

        press(window.checkBox("colourComposited"));
        RgbaImage alpha = SurfaceBuilder.colour(painting, BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.ALPHA, ColourCanvas.WHITE)));
        assertThat(alpha).isNotEqualTo(painting.colour());
        waitForColour(tab, alpha);
        waitForLit(tab, ReferenceRenderer.render(alpha, normals, Shading.PHONG, Lighting.defaults()));
        assertThat(pixels(onEdt(() -> tab.imagePane().image(PreviewMode.COLOUR)))).isEqualTo(alpha.pixels());

        @SuppressWarnings("unchecked") JComboBox<ColourMix> mix = (JComboBox<ColourMix>) window.comboBox("colourMix").target();
        onEdt(() -> { mix.setSelectedItem(ColourMix.KM); return null; });
        RgbaImage km = SurfaceBuilder.colour(painting, BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.KM, ColourCanvas.WHITE)));
        assertThat(km).as("half-covering dabs mix differently as pigment").isNotEqualTo(alpha);
        waitForColour(tab, km);
        waitForLit(tab, ReferenceRenderer.render(km, normals, Shading.PHONG, Lighting.defaults()));

        JTextField ground = (JTextField) window.textBox("groundColour").target();
        onEdt(() -> { ground.setText("#not"); ground.postActionEvent(); return null; });
        assertThat(window.label("lastError").text()).contains("#RRGGBB").contains("#not");
        assertThat(onEdt(() -> ground.getText())).isEqualTo("#FFFFFF");
        onEdt(() -> { ground.setText("#204060"); ground.postActionEvent(); return null; });
        waitForColour(tab, SurfaceBuilder.colour(painting, BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.KM, 0x204060))));

        // the "..." button's colour chooser sets the ground too
        javax.swing.JButton choose = (javax.swing.JButton) window.button("groundChoose").target();
        later(choose::doClick);
        var dialog = org.assertj.swing.finder.WindowFinder.findDialog(new org.assertj.swing.core.GenericTypeMatcher<javax.swing.JDialog>(javax.swing.JDialog.class) {
            @Override protected boolean isMatching(javax.swing.JDialog d) { return "Ground colour".equals(d.getTitle()) && d.isShowing(); }
        }).withTimeout(10_000).using(robot);
        javax.swing.JColorChooser chooser = robot.finder().findByType(dialog.target(), javax.swing.JColorChooser.class);
        assertThat(onEdt(() -> chooser.getColor().getRGB() & 0xFFFFFF)).as("the chooser opens on the ground now").isEqualTo(0x204060);
        onEdt(() -> { chooser.setColor(new java.awt.Color(0x336699)); return null; });
        press(dialog.button(org.assertj.swing.core.matcher.JButtonMatcher.withText("OK")));
        waitFor("the chosen ground", () -> ground.getText().equals("#336699"), 10);
        RgbaImage onBlue = SurfaceBuilder.colour(painting, BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.KM, 0x336699)));
        waitForColour(tab, onBlue);

        // a build with the choice on composites in its own pass, and gives the same colours
        int made = onEdt(() -> tab.composite().made());
        var before = onEdt(tab::surface);
        onEdt(() -> { tab.build(s -> {}); return null; });
        waitFor("the second build finished", () -> !tab.building() && tab.surface() != before, 60);
        assertThat(onEdt(() -> tab.surface().colour())).isEqualTo(onBlue);
        assertThat(onEdt(() -> tab.composite().made())).isEqualTo(made + 1);

        // the export writes what is shown; the viewers get the same colour and the lit bar's lighting
        assertThat(onEdt(() -> main.actions().get("exportColour").isEnabled())).isTrue();
        Path out = work.resolve("colour.png");
        assertThat(onEdt(() -> main.actions().maps().exportColour(tab, out))).isTrue();
        assertThat(ImageFiles.read(out).pixels()).isEqualTo(onBlue.pixels());

        press(window.checkBox("colourComposited"));
        waitForColour(tab, painting.colour());
        assertThat(onEdt(() -> main.actions().get("exportColour").isEnabled())).isFalse();
        assertThat(onEdt(() -> ((JCheckBox) window.checkBox("colourComposited").target()).isSelected())).isFalse();
    }

    private void waitForColour(PaintingTab tab, RgbaImage expected) {
        waitFor("the colour in effect", () -> tab.colour().equals(expected) && java.util.Arrays.equals(pixels(tab.imagePane().image(PreviewMode.COLOUR)), expected.pixels()), 60);
    }

    private void waitForLit(PaintingTab tab, RgbaImage expected) {
        waitFor("the lit preview", () -> {
            BufferedImage b = tab.imagePane().image(PreviewMode.LIT);
            return b != null && java.util.Arrays.equals(pixels(b), expected.pixels());
        }, 60);
    }

    private static int[] pixels(BufferedImage b) {
        if (b == null) return null;
        int[] px = b.getRGB(0, 0, b.getWidth(), b.getHeight(), null, 0, b.getWidth());
        for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
        return px;
    }
}
