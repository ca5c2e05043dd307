package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.Viewers;

/**
 * The Java 3D viewers (default JOGL pipeline, off-screen Canvas3D; needs an X display: run under xvfb-run) against
 * the CPU reference. At the nominal view the quad fills the image texel for pixel, so the OSMesa tolerance holds
 * (measured on Mesa 22.3 llvmpipe: worst 1/255).
 */
class Java3DViewerTest {
    static final ImageComparison TOLERANCE = OffscreenRendererTest.TOLERANCE;
    private static final int W = 96, H = 64;
    private static RgbaImage colour;
    private static NormalMap normals;

    @BeforeAll static void needsADisplay() {
        Assumptions.assumeTrue(org.treps.render.viewer.Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        colour = TestSurfaces.painting(W, H, 21);
        normals = TestSurfaces.bumpy(W, H, 22);
    }

    static Stream<Arguments> cases() {
        Lighting a = Lighting.defaults();
        Lighting b = a.withLights(List.of(Light.warm(0.8, 0.3, 0.4), new Light(0.1, 0.9, 0.5, 0.3, 0.5, 1.0))).withShininess(60).withBumpStrength(1.5);
        return Stream.of(Shading.values()).flatMap(s -> Stream.of(Arguments.of(s, 0, a), Arguments.of(s, 1, b)));
    }

    @ParameterizedTest(name = "{0} lighting {1}") @MethodSource("cases")
    void matchesTheCpuReference(Shading shading, int index, Lighting lighting) {
        try (CanvasViewer viewer = Viewers.create(shading, Canvases.offScreen(W, H), colour, normals, lighting)) {
            RgbaImage actual = toRgba(viewer.renderOffScreen());
            RgbaImage expected = ReferenceRenderer.render(colour, normals, shading, lighting);
            assertThat(TOLERANCE.compare("java3d-" + shading.cliName() + "-" + index, expected, actual)).isNull();
        }
    }

    @Test void changingTheLightingChangesTheNextFrame() {
        Lighting first = Lighting.defaults(), second = first.withLight(Light.warm(0.9, 0.8, 0.3)).withSpecular(0.9);
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, first)) {
            viewer.renderOffScreen();
            RgbaImage again = toRgba(viewer.renderOffScreen());
            assertThat(TOLERANCE.compare("java3d-again", ReferenceRenderer.render(colour, normals, Shading.PHONG, first), again)).isNull();
            viewer.setLighting(second);
            RgbaImage actual = toRgba(viewer.renderOffScreen());
            assertThat(TOLERANCE.compare("java3d-relit", ReferenceRenderer.render(colour, normals, Shading.PHONG, second), actual)).isNull();
        }
    }

    @Test void gouraudFollowsALiveBumpStrengthChange() {
        Lighting first = Lighting.defaults(), second = first.withBumpStrength(2.5).withLight(new Light(0.1, 0.2, 0.4, 0.4, 0.7, 1.0));
        try (CanvasViewer viewer = Viewers.create(Shading.GOURAUD, Canvases.offScreen(W, H), colour, normals, first)) {
            viewer.renderOffScreen();
            viewer.setLighting(second);
            RgbaImage actual = toRgba(viewer.renderOffScreen());
            assertThat(TOLERANCE.compare("java3d-gouraud-bump", ReferenceRenderer.render(colour, normals, Shading.GOURAUD, second), actual)).isNull();
        }
    }

    @Test void offAxisHeadCouplingMovesTheEyeAndTheHighlight() {
        Lighting l = Lighting.defaults().withMaterial(0.1, 0.5, 1.0, 80).withLight(Light.white(0.5, 0.5, 0.6));
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), TestSurfaces.uniform(W, H, 0x505050),
                NormalMap.flat(W, H), l)) {
            RgbaImage centred = toRgba(viewer.renderCurrentView());
            viewer.setViewerOffsetSource(() -> new ViewerOffset(0.8, 0), new HeadCoupling(20, true));
            RgbaImage moved = toRgba(viewer.renderCurrentView());   // the frame drawn with the moved viewer
            assertThat(viewer.lighting().viewerX()).isCloseTo(0.9, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(viewer.lastDrawnFrame().uniforms().get("viewerPos")[0]).as("the highlight's viewer GL drew with").isCloseTo(0.9f, org.assertj.core.data.Offset.offset(1e-6f));
            // the mirror highlight of a light over the centre sits halfway to the eye: it moves right with the head
            assertThat(OffscreenRendererTest.brightest(moved)[0]).isGreaterThan(OffscreenRendererTest.brightest(centred)[0] + 3);
        }
    }

    @Test void canvasesOverTheTextureLimitAreShrunkWithANotice() {
        List<String> notices = new java.util.ArrayList<>();
        int w = Viewers.MAX_TEXTURE_SIDE + 6;
        try (CanvasViewer viewer = Viewers.create(Shading.FLAT, Canvases.offScreen(64, 8), TestSurfaces.uniform(w, 2, 0x336699),
                NormalMap.flat(w, 2), Lighting.defaults(), notices::add)) {
            assertThat(notices).singleElement().asString().contains("shrunk by 2");
        }
    }

    @Test void keysAdjustLightAndMaterial() {
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, Lighting.defaults())) {
            boolean[] escaped = {false};
            org.treps.render.viewer.LightControls.attach(viewer, () -> escaped[0] = true);
            Lighting before = viewer.lighting();
            for (int key : new int[] {java.awt.event.KeyEvent.VK_W, java.awt.event.KeyEvent.VK_Q, java.awt.event.KeyEvent.VK_E,
                    java.awt.event.KeyEvent.VK_C, java.awt.event.KeyEvent.VK_PAGE_DOWN, java.awt.event.KeyEvent.VK_ESCAPE})
                // an off-screen canvas never holds the keyboard focus, so AWT would drop a dispatched key: call the listeners
                for (var listener : viewer.canvas().getKeyListeners())
                    listener.keyPressed(new java.awt.event.KeyEvent(viewer.canvas(), java.awt.event.KeyEvent.KEY_PRESSED,
                            0, 0, key, java.awt.event.KeyEvent.CHAR_UNDEFINED));
            Lighting after = viewer.lighting();
            assertThat(after.specular()).isCloseTo(before.specular() + 0.1, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(after.shininess()).isCloseTo(before.shininess() * 1.25, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(after.bumpStrength()).isEqualTo(before.bumpStrength() + 0.25);
            assertThat(after.light().rgb()).isEqualTo(Light.warm(0, 0, 0).rgb());
            assertThat(after.light().z()).isLessThan(before.light().z());
            assertThat(escaped[0]).isTrue();
            // the live uniforms follow: the next frame is the reference under the new lighting
            RgbaImage actual = toRgba(viewer.renderOffScreen());
            assertThat(TOLERANCE.compare("java3d-keys", ReferenceRenderer.render(colour, normals, Shading.PHONG, after), actual)).isNull();
        }
    }

    static RgbaImage toRgba(BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        int[] px = image.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
        return new RgbaImage(w, h, px);
    }
}
