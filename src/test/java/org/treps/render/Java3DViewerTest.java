package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.GraphicsEnvironment;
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
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "Java 3D needs an X display (run under xvfb-run)");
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
            RgbaImage centred = toRgba(viewer.renderOffScreen());
            viewer.setViewerOffsetSource(() -> new ViewerOffset(0.8, 0), new HeadCoupling(20, true));
            RgbaImage moved = toRgba(viewer.renderOffScreen());
            assertThat(viewer.lighting().viewerX()).isCloseTo(0.9, org.assertj.core.data.Offset.offset(1e-9));
            // the mirror highlight of a light over the centre sits halfway to the eye: it moves right with the head
            assertThat(OffscreenRendererTest.brightest(moved)[0]).isGreaterThan(OffscreenRendererTest.brightest(centred)[0] + 3);
        }
    }

    static RgbaImage toRgba(BufferedImage image) {
        int w = image.getWidth(), h = image.getHeight();
        int[] px = image.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0; i < px.length; i++) px[i] |= 0xff000000;
        return new RgbaImage(w, h, px);
    }
}
