package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/**
 * The Java 3D viewer's relief (off-screen canvas, needs an X display) against the CPU reference, with the tolerance
 * of {@link ReliefRenderingTest}, and its shadow switch. At the nominal view the quad fills the canvas texel for pixel.
 */
class Java3DReliefTest {
    private static final int W = 96, H = 72;
    private static RgbaImage colour;
    private static HeightMap heights;
    private static NormalMap normals;
    private static final double DEPTH = 8;

    @BeforeAll static void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        colour = TestSurfaces.painting(W, H, 5);
        heights = ReliefScenes.blobs(W, H, 6);
        normals = ReliefScenes.normals(heights, DEPTH);
    }

    @Test void shadowsAndOcclusionMatchTheReferenceAndSwitchOff() {
        Lighting raking = Lighting.defaults().withLight(Light.white(-0.2, 0.3, 0.15));
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals,
                ReliefMaps.bake(heights, DEPTH), Relief.DEFAULT, raking, n -> {})) {
            assertThat(viewer.hasRelief()).isTrue();
            RgbaImage lit = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            ReliefRenderingTest.assertClose("java3d-relief", ReferenceRenderer.render(colour, normals, heights, DEPTH,
                    Relief.DEFAULT, Shading.PHONG, raking), lit);
            viewer.setRelief(Relief.NONE);
            RgbaImage flat = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            assertThat(OffscreenRendererTest.TOLERANCE.compare("java3d-relief-off",
                    ReferenceRenderer.render(colour, normals, Shading.PHONG, raking), flat)).isNull();
        }
    }
}
