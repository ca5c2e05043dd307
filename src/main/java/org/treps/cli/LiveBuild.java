package org.treps.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import org.treps.compose.BuildOptions;
import org.treps.compose.LiveNormals;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.render.viewer.CanvasViewer;

/**
 * {@code treps view --live}: builds the painting on a thread of its own while the viewer shows it, handing
 * the viewer the normal map of the canvas so far every few hundred strokes (at most every ~100 ms, see
 * {@link LiveNormals}), then the finished maps.
 */
final class LiveBuild {
    /** Partial canvases are offered every this many strokes, as in the GUI. */
    static final int EVERY = 300;

    private LiveBuild() {}

    /** @return done when the build has finished (or failed) and the viewer shows its result */
    static CompletableFuture<Void> start(SurfaceOptions.LiveStart s, CanvasViewer viewer, PrintWriter err) {
        CompletableFuture<Void> done = new CompletableFuture<>();
        Thread t = new Thread(() -> {
            try {
                run(s, viewer, err);
            } finally {
                done.complete(null);
            }
        }, "treps-live-build");
        t.setDaemon(true);
        t.start();
        return done;
    }

    private static void run(SurfaceOptions.LiveStart s, CanvasViewer viewer, PrintWriter err) {
        long t0 = System.nanoTime();
        try (LiveNormals lit = new LiveNormals(s.chain(), f -> viewer.showGrowing(s.painting().colour(), f.normals()))) {
            Surface built = SurfaceBuilder.build(s.painting(), s.chain(),
                    BuildOptions.defaults().withLiveView(lit, EVERY).withColour(s.colour()));
            lit.close();
            viewer.setMaps(s.colour() != null ? built.colour() : s.painting().colour(), built.normalMap());
            ViewCommand.say(err, String.format(Locale.ROOT, "live view: built %s in %.1f s, %d frame%s on the way",
                    s.painting().name(), (System.nanoTime() - t0) / 1e9, lit.frames(), lit.frames() == 1 ? "" : "s"));
        } catch (RuntimeException e) {
            // the window stays open on what was built so far; the user hears why it stopped growing
            ViewCommand.say(err, "the live build stopped: " + (e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName()));
        }
    }
}
