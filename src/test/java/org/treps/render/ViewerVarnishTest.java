package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.event.KeyEvent;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.LightControls;
import org.treps.render.viewer.Viewers;

/**
 * The varnish is a live control in the Java 3D viewer: a viewer started without a coat (compiled without it, for
 * speed) gets one from the V key and loses it again from B, each frame matching the CPU reference.
 */
class ViewerVarnishTest {
    private static final int W = 96, H = 64;
    private static RgbaImage colour;
    private static NormalMap normals;
    /** The paint's own highlight off, so the coat is what shines. */
    private static final Lighting MATTE = Lighting.defaults().withLight(Light.white(0.35, 0.4, 0.8)).withSpecular(0);

    @BeforeAll static void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        colour = TestSurfaces.painting(W, H, 41);
        normals = TestSurfaces.bumpy(W, H, 42);
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "COOK_TORRANCE"})
    void theVKeyPutsACoatOnAViewerStartedWithoutOneAndBTakesItOff(Shading shading) {
        try (CanvasViewer viewer = Viewers.create(shading, Canvases.offScreen(W, H), colour, normals, MATTE)) {
            LightControls.attach(viewer, () -> {});
            RgbaImage bare = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-varnish-bare", ReferenceRenderer.render(colour, normals, shading, MATTE), bare)).isNull();

            for (int i = 0; i < 10; i++) press(viewer, KeyEvent.VK_V);
            Lighting coated = viewer.userLighting();
            assertThat(coated.varnish().gloss()).isEqualTo(1.0);
            RgbaImage expected = ReferenceRenderer.render(colour, normals, shading, coated);
            assertThat(expected).as("the coat shows in the reference").isNotEqualTo(ReferenceRenderer.render(colour, normals, shading, MATTE));
            RgbaImage shown = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-varnish-on-" + shading.cliName(), expected, shown)).isNull();

            press(viewer, KeyEvent.VK_Y);   // a sharper coat: a live uniform of the new program
            Lighting sharper = viewer.userLighting();
            assertThat(sharper.varnish().roughness()).isLessThan(coated.varnish().roughness());
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-varnish-sharper-" + shading.cliName(),
                    ReferenceRenderer.render(colour, normals, shading, sharper), Java3DViewerTest.toRgba(viewer.renderOffScreen()))).isNull();

            for (int i = 0; i < 10; i++) press(viewer, KeyEvent.VK_B);
            assertThat(viewer.userLighting().varnish().gloss()).isEqualTo(0.0);
            RgbaImage off = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-varnish-off-" + shading.cliName(),
                    ReferenceRenderer.render(colour, normals, shading, viewer.userLighting()), off)).isNull();
        }
    }

    /** An off-screen canvas never holds the keyboard focus, so AWT would drop a dispatched key: call the listeners. */
    private static void press(CanvasViewer viewer, int key) {
        for (var listener : List.of(viewer.canvas().getKeyListeners()))
            listener.keyPressed(new KeyEvent(viewer.canvas(), KeyEvent.KEY_PRESSED, 0, 0, key, KeyEvent.CHAR_UNDEFINED));
    }
}
