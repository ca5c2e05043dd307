package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.GraphicsEnvironment;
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
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "needs an X display (run under xvfb-run)");
        maps = TestSurfaces.writePngs(dir, TestSurfaces.painting(64, 40, 41), TestSurfaces.bumpy(64, 40, 42));
    }

    @Test void viewOpensAWindowAndCloses() {
        assertThat(Main.run("view", "--colour", maps[0].toString(), "--normal", maps[1].toString(), "--shader", "cook-torrance",
                "--exit-after", "1.5")).isEqualTo(Main.OK);
    }

    @Test void kioskWithoutACameraSweepsTheLightAndCloses() {
        assertThat(Main.run("kiosk", "--colour", maps[0].toString(), "--normal", maps[1].toString(), "--shader", "gouraud",
                "--exit-after", "1.5")).isEqualTo(Main.OK);
    }
}
