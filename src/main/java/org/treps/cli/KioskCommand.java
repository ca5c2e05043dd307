package org.treps.cli;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.LightSweep;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code treps kiosk}: full screen for a gallery wall; the head tracker or a slow light sweep drives it. */
@Command(name = "kiosk", mixinStandardHelpOptions = true,
        description = "Show the lit canvas full screen, cursor hidden; Esc exits. Without a camera the light sweeps slowly.")
final class KioskCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--sweep-seconds", paramLabel = "S", defaultValue = "40", description = "Period of the automatic light sweep (default ${DEFAULT-VALUE}).")
    double sweepSeconds;

    @Option(names = "--exit-after", hidden = true, paramLabel = "SECONDS")
    Double exitAfter;

    @Mixin LightingMixin light;

    @Mixin ReliefOptions relief;

    @Mixin HeadTrackingOptions tracking;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() throws Exception {
        ViewCommand.requireDisplay("kiosk");
        HeadCoupling coupling = tracking.coupling();
        PaintingSurfaces.Surface surface = maps.surface();
        PrintWriter err = spec.commandLine().getErr();
        CanvasViewer viewer = Viewers.create(light.shading(), Canvases.onScreen(), surface.colour(), surface.normals(),
                relief.maps(surface.heights(), surface.chainDepth()), relief.relief(null), light.lighting(),
                notice -> err.println("treps: " + notice));
        Runnable sweepInstead = () -> viewer.setLightSweep(LightSweep.ellipse(viewer.lighting().light(), sweepSeconds));
        try (TrackedViewerOffset head = tracking.open()) {
            viewer.setViewerOffsetSource(head, coupling);
            String failure = head.start(ViewCommand.CAMERA_WAIT_SECONDS, later -> {
                // the camera went away mid-session: say so once, recentre, and keep the screen moving
                viewer.setViewerOffsetSource(null, coupling);
                sweepInstead.run();
                ViewCommand.say(err, ViewCommand.trackingOff(later, SWEEP));
            });
            String notice = null;
            if (failure != null) {
                viewer.setViewerOffsetSource(null, coupling);
                sweepInstead.run();
                notice = ViewCommand.trackingOff(failure, SWEEP);
                ViewCommand.say(err, notice);
            }
            ViewerWindow w = ViewerWindow.kiosk(viewer, "TRePS kiosk", notice == null ? null : notice + " Esc exits.");
            ViewCommand.closeAfter(w, exitAfter);
            w.awaitClose();
        }
        return Main.OK;
    }

    private static final String SWEEP = "the light sweeps slowly by itself.";
}
