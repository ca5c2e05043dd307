package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/** The Java 3D viewer compiles LINEAR_LIGHT from the same lit.glsl and matches the CPU reference, moved light included. */
class ViewerLinearLightTest {
    private static final int W = 96, H = 64;

    @Test void aLinearLightViewerMatchesTheReferenceAndKeepsTheSwitchWhenTheLightMoves() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        RgbaImage colour = TestSurfaces.painting(W, H, 71);
        NormalMap normals = TestSurfaces.bumpy(W, H, 72);
        Lighting linear = Lighting.defaults().withLinearLight(true);
        try (CanvasViewer viewer = Viewers.create(Shading.BLINN_PHONG, Canvases.offScreen(W, H), colour, normals, linear)) {
            RgbaImage expected = ReferenceRenderer.render(colour, normals, Shading.BLINN_PHONG, linear);
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-linear", expected, Java3DViewerTest.toRgba(viewer.renderOffScreen()))).isNull();
            viewer.setLighting(viewer.userLighting().withFirstLight(Light.white(0.8, 0.2, 0.5)));   // as the light controls move it
            assertThat(viewer.userLighting().linearLight()).isTrue();
            RgbaImage moved = ReferenceRenderer.render(colour, normals, Shading.BLINN_PHONG, viewer.userLighting());
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-linear-moved", moved, Java3DViewerTest.toRgba(viewer.renderOffScreen()))).isNull();
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-linear-vs-stored", ReferenceRenderer.render(colour, normals, Shading.BLINN_PHONG,
                    viewer.userLighting().withLinearLight(false)), Java3DViewerTest.toRgba(viewer.renderOffScreen()))).as("the switch shows").isNotNull();
        }
    }
}
