package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.Test;
import org.treps.cli.Cli;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.Viewers;

/** The live 3-D view: a running viewer takes new maps (as a build grows) and {@code treps view --live} feeds it. Needs xvfb-run. */
class LiveViewerTest {
    private static final int W = 96, H = 64;

    @BeforeAll static void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "GOURAUD", "COOK_TORRANCE"})
    void newMapsShowInTheNextFrame(Shading shading) {
        RgbaImage first = TestSurfaces.painting(W, H, 31), second = TestSurfaces.painting(W, H, 32);
        NormalMap bumpy = TestSurfaces.bumpy(W, H, 33);
        Lighting l = Lighting.defaults();
        try (CanvasViewer viewer = Viewers.create(shading, Canvases.offScreen(W, H), first, NormalMap.flat(W, H), l)) {
            viewer.renderOffScreen();
            viewer.setMaps(second, bumpy);
            RgbaImage actual = Java3DViewerTest.toRgba(viewer.renderOffScreen());
            assertThat(Java3DViewerTest.TOLERANCE.compare("live-" + shading.cliName(), ReferenceRenderer.render(second, bumpy, shading, l), actual)).isNull();
            assertThatThrownBy(() -> viewer.setMaps(TestSurfaces.painting(W + 1, H, 1), NormalMap.flat(W + 1, H)))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("shows 96x64");
        }
    }

    /**
     * A live build refills the normal texture in place (and leaves the colour texture alone), at reduced resolution
     * while it grows (a 1200x64 canvas: one normal in 3 x 3 texels); its last maps must show
     * exactly as a viewer opened on them does, pixel for pixel, whether the refills come before the viewer's first
     * frame or between frames (off-screen frames after the first re-send the GL state, Canvases.OffScreenCanvas).
     */
    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "GOURAUD"})
    void theLastMapsOfALiveBuildShowExactlyAsAViewerOpenedOnThem(Shading shading) {
        int w = 1200, h = 64;
        RgbaImage colour = TestSurfaces.painting(w, h, 41);
        NormalMap finished = TestSurfaces.bumpy(w, h, 44);
        Lighting l = Lighting.defaults();
        RgbaImage expected, growing, actual;
        try (CanvasViewer fresh = Viewers.create(shading, Canvases.offScreen(w, h), colour, finished, l)) {
            expected = Java3DViewerTest.toRgba(fresh.renderOffScreen());
        }
        try (CanvasViewer live = Viewers.create(shading, Canvases.offScreen(w, h), colour, NormalMap.flat(w, h), l)) {
            live.showGrowing(colour, finished);
            growing = Java3DViewerTest.toRgba(live.renderOffScreen());
        }
        try (CanvasViewer live = Viewers.create(shading, Canvases.offScreen(w, h), colour, NormalMap.flat(w, h), l)) {
            live.showGrowing(colour, TestSurfaces.bumpy(w, h, 42));
            live.showGrowing(new RgbaImage(w, h, colour.pixels().clone()), TestSurfaces.bumpy(w, h, 43));   // same pixels, another image
            live.setMaps(colour, finished);
            actual = Java3DViewerTest.toRgba(live.renderOffScreen());
        }
        RgbaImage between;
        try (CanvasViewer live = Viewers.create(shading, Canvases.offScreen(w, h), colour, NormalMap.flat(w, h), l)) {
            live.renderOffScreen();
            live.showGrowing(colour, TestSurfaces.bumpy(w, h, 42));
            live.renderOffScreen();
            live.setMaps(colour, finished);
            between = Java3DViewerTest.toRgba(live.renderOffScreen());
        }
        assertThat(differing(between, expected)).as("pixels where the third frame of a live viewer differs from a fresh viewer's").isZero();
        assertThat(differing(growing, expected)).as("pixels where a growing frame (reduced resolution) differs from the full one").isPositive();
        assertThat(differing(actual, expected)).as("pixels where the live viewer's frame of the finished maps differs from a fresh viewer's").isZero();
    }

    private static int differing(RgbaImage a, RgbaImage b) {
        int n = 0;
        for (int i = 0; i < a.pixels().length; i++) if (a.pixels()[i] != b.pixels()[i]) n++;
        return n;
    }

    @Test void viewLiveBuildsWhileTheWindowIsOpenAndSaysHowManyFramesItShowed() {
        Cli r = Cli.run("view", Path.of("samples", "astronaut-dabs").toString(), "--live", "--exit-after", "0.5");
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.err()).containsPattern("live view: built astronaut-dabs in [0-9.]+ s, [1-9][0-9]* frames? on the way");
    }

    @Test void viewLiveNeedsAPainting() {
        Cli r = Cli.run("view", "--colour", "a.png", "--normal", "b.png", "--live");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("--live builds a PAINTING while it shows it");
    }
}
