package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Main;

/** {@code treps view} and {@code treps kiosk} open, run and close by themselves (needs xvfb-run). */
class ViewCommandsTest {
    @TempDir Path dir;
    private Path[] maps;

    @BeforeEach void maps() throws Exception {
        Assumptions.assumeTrue(org.treps.render.viewer.Canvases.displayAvailable(), "needs an X display (run under xvfb-run)");
        maps = TestSurfaces.writePngs(dir, TestSurfaces.painting(64, 40, 41), TestSurfaces.bumpy(64, 40, 42));
    }

    @Test void viewOpensAWindowAndCloses() {
        assertThat(Main.run("view", "--colour", maps[0].toString(), "--normal", maps[1].toString(), "--shader", "cook-torrance",
                "--exit-after", "1.5")).isEqualTo(Main.OK);
    }

    @Test void viewStartsInASavedViewStateAndRefusesABadOne() throws Exception {
        Lighting l = Lighting.defaults().withLight(Light.towards(0.3, 0.4, 0.8)).withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING));
        double[] m = new double[16];
        new org.jogamp.java3d.Transform3D().get(m);
        Path state = dir.resolve("state.json");
        new org.treps.render.viewer.ViewState(Shading.BLINN_PHONG, l, Relief.NONE, m).save(state, null);
        assertThat(Main.run("view", "--colour", maps[0].toString(), "--normal", maps[1].toString(), "--mode", "raking",
                "--view-state", state.toString(), "--exit-after", "1.5")).isEqualTo(Main.OK);
        java.nio.file.Files.writeString(state, "[1, 2");
        assertThat(Main.run("view", "--colour", maps[0].toString(), "--normal", maps[1].toString(),
                "--view-state", state.toString(), "--exit-after", "1.5")).isEqualTo(Main.BAD_INPUT);
    }

    @Test void kioskWithoutACameraSweepsTheLightAndCloses() {
        assertThat(Main.run("kiosk", "--colour", maps[0].toString(), "--normal", maps[1].toString(), "--shader", "gouraud",
                "--exit-after", "1.5")).isEqualTo(Main.OK);
    }
}
