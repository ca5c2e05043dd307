package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jogamp.java3d.Transform3D;
import org.jogamp.vecmath.Vector3d;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.LightControls;
import org.treps.render.viewer.ViewState;
import org.treps.render.viewer.Viewers;

/** The inspection modes and the view state in the Java 3D viewer (off-screen canvas; needs an X display). */
class ViewerModesTest {
    private static final int W = 96, H = 64;
    private static RgbaImage colour;
    private static NormalMap normals;

    @TempDir Path dir;

    @BeforeAll static void needsADisplay() {
        Assumptions.assumeTrue(Canvases.displayAvailable(), "Java 3D needs an X display (run under xvfb-run)");
        colour = TestSurfaces.painting(W, H, 31);
        normals = TestSurfaces.bumpy(W, H, 32);
    }

    private static Lighting lit(RenderMode.Kind kind) {
        return Lighting.defaults().withLights(List.of(Light.towards(-0.4, 0.5, 0.6), Light.warm(0.8, 0.7, 0.4)))
                .withMode(RenderMode.DEFAULT.withKind(kind));
    }

    @Test void everyModeMatchesTheCpuReferenceAndSwitchesLive() {
        try (CanvasViewer viewer = Viewers.create(Shading.BLINN_PHONG, Canvases.offScreen(W, H), colour, normals, lit(RenderMode.Kind.DEFAULT))) {
            for (RenderMode.Kind kind : RenderMode.Kind.values()) {
                viewer.setLighting(lit(kind));
                RgbaImage actual = Java3DViewerTest.toRgba(viewer.renderOffScreen());
                RgbaImage expected = ReferenceRenderer.render(colour, normals, Shading.BLINN_PHONG, lit(kind));
                assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-mode-" + kind.cliName(), expected, actual)).as(kind.cliName()).isNull();
            }
        }
    }

    @Test void viewStateRoundTripsWithASnapshotBesideIt() throws Exception {
        Lighting saved = lit(RenderMode.Kind.SPECULAR_ENHANCEMENT).withBumpStrength(1.5);
        saved = saved.withMode(saved.mode().withSpecularEnhancement(0.2, 0.9, 90));
        try (CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.offScreen(W, H), colour, normals, saved)) {
            LightControls controls = LightControls.attach(viewer, () -> {});
            List<String> said = new ArrayList<>();
            controls.setMessages(said::add);
            Path state = dir.resolve("inspect.json");
            controls.setStateFile(state);
            controls.saveState();
            assertThat(state).isRegularFile();
            Path png = dir.resolve("inspect.png");
            RgbaImage snapshot = ImageFiles.read(png);
            assertThat(Java3DViewerTest.TOLERANCE.compare("java3d-snapshot", ReferenceRenderer.render(colour, normals, Shading.PHONG, saved), snapshot)).isNull();

            // zoom in, change everything, then restore
            Transform3D zoomed = viewer.viewTransform();
            zoomed.setTranslation(new Vector3d(0.2, -0.1, 1.5));
            viewer.setViewTransform(zoomed);
            Transform3D expectedView = viewer.viewTransform();
            controls.saveState();
            viewer.setLighting(Lighting.defaults().withLights(List.of(Light.white(0.1, 0.1, 0.3), Light.white(0.9, 0.9, 0.3))));
            viewer.resetView();
            controls.restoreState();
            assertThat(viewer.userLighting()).isEqualTo(saved);
            assertThat(viewer.viewTransform()).isEqualTo(expectedView);
            assertThat(said).last().asString().contains("restored").contains("specular-enhancement");

            Files.writeString(state, "{\"version\": 1, \"shader\": \"phong\"");
            controls.restoreState();
            assertThat(said).last().asString().contains(state.toString()).contains("not a TRePS view state");
            assertThat(viewer.userLighting()).isEqualTo(saved);
        }
    }

    @Test void viewStateJsonReadsBackExactly() throws Exception {
        Lighting l = lit(RenderMode.Kind.UNSHARP).withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.UNSHARP).withUnsharp(3.5, 4))
                .withVarnish(new Varnish(0.7, 0.09, 3));
        double[] m = new double[16];
        new Transform3D().get(m);
        ViewState s = new ViewState(Shading.COOK_TORRANCE, l, Relief.DEFAULT.withLightSize(0.05), m);
        Path f = dir.resolve("s.json");
        s.save(f, null, org.treps.io.InputFiles.NONE);
        ViewState back = ViewState.read(f);
        assertThat(back.lighting()).isEqualTo(l);
        assertThat(back.shading()).isEqualTo(Shading.COOK_TORRANCE);
        assertThat(back.relief()).isEqualTo(Relief.DEFAULT.withLightSize(0.05));
        assertThat(back.view()).containsExactly(m);
        // a state saved before the varnish existed reads as no coat
        @SuppressWarnings("unchecked")
        java.util.Map<String, Object> tree = (java.util.Map<String, Object>) org.treps.io.Json.read(s.toJson());
        tree.remove("varnish");
        String old = org.treps.io.Json.write(tree);
        assertThat(old).doesNotContain("varnish");
        Path oldFile = dir.resolve("old.json");
        Files.writeString(oldFile, old);
        assertThat(ViewState.read(oldFile).lighting().varnish()).isEqualTo(Varnish.NONE);
    }
}
