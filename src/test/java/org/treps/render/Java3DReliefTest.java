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
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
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
        // ReliefRenderingTest's far light: the scene where the horizon map and the ray march agree by design
        Lighting raking = Lighting.defaults().withLight(Light.white(-3, 0.5, 1.2));
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals,
                ReliefMaps.bake(heights, DEPTH), Relief.DEFAULT, raking, n -> {})) {
            assertThat(viewer.hasRelief()).isTrue();
            RgbaImage lit = Java3DViewerTest.toRgba(viewer.renderCurrentView());
            ReliefRenderingTest.assertClose("java3d-relief", ReferenceRenderer.render(colour, normals, heights, DEPTH,
                    Relief.DEFAULT, Shading.PHONG, raking), lit);
            viewer.setRelief(Relief.NONE);
            RgbaImage flat = Java3DViewerTest.toRgba(viewer.renderCurrentView());   // the frame drawn with the variant without relief
            assertThat(OffscreenRendererTest.TOLERANCE.compare("java3d-relief-off",
                    ReferenceRenderer.render(colour, normals, Shading.PHONG, raking), flat)).isNull();
        }
    }

    @Test void offAxisHeadCouplingShowsParallaxWhileTheWindowStays() {
        int w = 128, h = 128, side = 48;
        double depth = 16;
        RgbaImage noise = ReliefScenes.noise(w, h, 21);
        HeightMap plateau = ReliefScenes.plateau(w, h, side);
        NormalMap n = ReliefScenes.normals(plateau, depth);
        Lighting above = Lighting.defaults().withLight(Light.white(0.5, 0.5, 3)).withMaterial(0.4, 0.6, 0, 32);
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(w, h), noise, n,
                ReliefMaps.bake(plateau, depth), Relief.NONE, above, x -> {})) {
            RgbaImage headOn = Java3DViewerTest.toRgba(viewer.renderCurrentView());
            HeadCoupling offAxis = new HeadCoupling(15, true);
            viewer.setViewerOffsetSource(() -> new ViewerOffset(-1, 0), offAxis);   // the head at the window's left edge
            RgbaImage seen = Java3DViewerTest.toRgba(viewer.renderCurrentView());   // the frame drawn with the tracked eye
            Relief.Eye eye = viewer.relief().eye();
            assertThat(eye).isNotNull();
            assertThat(eye.x()).isCloseTo(0, org.assertj.core.data.Offset.offset(1e-9));
            double hc = depth / w, shift = (0.5 - eye.x()) * hc / (eye.z() - hc) * w;
            int lo = (w - side) / 2 + 6, hi = (w + side) / 2 - 6;
            int[] moved = ReliefScenes.bestShift(headOn, seen, lo, lo, hi, hi, 16);
            assertThat(moved[0]).as("plateau shift, px (expected %.1f)", shift).isCloseTo((int) Math.round(shift), org.assertj.core.data.Offset.offset(1));
            assertThat(moved[1]).isZero();
            // the window (the canvas plane) stays put: ground on the eye's side does not move
            assertThat(ReliefScenes.bestShift(headOn, seen, 4, 8, 34, 120, 6)).containsExactly(0, 0);
        }
    }
}
