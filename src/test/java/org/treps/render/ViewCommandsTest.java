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
        new org.treps.render.viewer.ViewState(Shading.BLINN_PHONG, l, Relief.NONE, m).save(state, null, org.treps.io.InputFiles.NONE);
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

    /**
     * Issue 26: {@code --view-state art.json} beside {@code --colour art.png} makes art.png the snapshot's name. F5 in
     * the window must be one line on stderr and leave art.png as it was (the window gets the keys as a person's would).
     */
    @Test void f5InTheViewWindowRefusesToReplaceTheColourImage() throws Exception {
        Path art = java.nio.file.Files.move(maps[0], dir.resolve("art.png"));
        byte[] before = java.nio.file.Files.readAllBytes(art);
        java.util.concurrent.CompletableFuture<org.treps.cli.Cli> run = java.util.concurrent.CompletableFuture.supplyAsync(() ->
                org.treps.cli.Cli.run("view", "--colour", art.toString(), "--normal", maps[1].toString(), "--view-state", dir.resolve("art.json").toString(),
                        "--exit-after", "60"));
        java.awt.Component canvas = awaitViewerCanvas(run);
        for (int key : new int[] {java.awt.event.KeyEvent.VK_F5, java.awt.event.KeyEvent.VK_ESCAPE})
            java.awt.EventQueue.invokeAndWait(() -> canvas.dispatchEvent(
                    new java.awt.event.KeyEvent(canvas, java.awt.event.KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, key, java.awt.event.KeyEvent.CHAR_UNDEFINED)));
        org.treps.cli.Cli done = run.get(30, java.util.concurrent.TimeUnit.SECONDS);
        assertThat(done.code()).as(done.toString()).isEqualTo(Main.OK);
        assertThat(done.errLines()).filteredOn(l -> l.contains("view")).singleElement().asString()
                .startsWith("treps: could not save the view: ").contains("art.png").contains("refusing to overwrite an input");
        assertThat(done.err()).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(java.nio.file.Files.readAllBytes(art)).isEqualTo(before);
        assertThat(dir.resolve("art.json")).doesNotExist();
    }

    /** The canvas of the `treps view` window once it shows; fails early if the command ended without one. */
    private static java.awt.Component awaitViewerCanvas(java.util.concurrent.CompletableFuture<?> run) {
        long deadline = System.nanoTime() + java.util.concurrent.TimeUnit.SECONDS.toNanos(60);
        while (System.nanoTime() < deadline) {
            assertThat(run).as("treps view ended before its window showed").isNotDone();
            for (java.awt.Frame f : java.awt.Frame.getFrames())
                if (f.isShowing() && f.getTitle().startsWith("TRePS - ") && f.getComponentCount() > 0 && f.getComponent(0).isShowing())
                    return f.getComponent(0);
            java.util.concurrent.locks.LockSupport.parkNanos(20_000_000);   // polls the window list; no event says a frame opened
        }
        throw new AssertionError("no viewer window within 60 s");
    }
}
