package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.LightSweep;
import org.treps.render.viewer.ViewerOffset;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code treps kiosk}: full screen for a gallery wall; the head tracker or a slow light sweep drives it. */
@Command(name = "kiosk", mixinStandardHelpOptions = true,
        description = "Show the lit canvas full screen, cursor hidden; Esc exits. Without a camera the light sweeps slowly.")
final class KioskCommand implements Callable<Integer> {
    @Parameters(index = "0", arity = "0..1", paramLabel = "PAINTING", description = "A painting to build the surface from (or give --colour and --normal).")
    Path painting;

    @Option(names = "--colour", paramLabel = "C.png", description = "Colour image.")
    Path colour;

    @Option(names = "--normal", paramLabel = "N.png", description = "Normal map, same size as the colour image.")
    Path normal;

    @Option(names = "--camera", paramLabel = "N", defaultValue = "0", description = "Camera index for head tracking (default ${DEFAULT-VALUE}).")
    int camera;

    @Option(names = "--tilt", paramLabel = "DEGREES", defaultValue = "15", description = "Largest canvas tilt the head drives (default ${DEFAULT-VALUE}).")
    double tilt;

    @Option(names = "--off-axis", description = "Head-coupled off-axis projection instead of tilting the canvas.")
    boolean offAxis;

    @Option(names = "--sweep-seconds", paramLabel = "S", defaultValue = "40", description = "Period of the automatic light sweep (default ${DEFAULT-VALUE}).")
    double sweepSeconds;

    @Option(names = "--exit-after", hidden = true, paramLabel = "SECONDS")
    Double exitAfter;

    @Mixin LightingMixin light;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() throws Exception {
        ViewCommand.requireDisplay("kiosk");
        PaintingSurfaces.Surface surface = RenderCommand.surface(painting, colour, normal, spec.commandLine());
        HeadCoupling coupling;
        try {
            coupling = new HeadCoupling(tilt, offAxis);
        } catch (IllegalArgumentException e) {
            throw new org.treps.model.BadInputException("--tilt: " + e.getMessage());
        }
        CanvasViewer viewer = Viewers.create(light.shading(), Canvases.onScreen(), surface.colour(), surface.normals(), light.lighting());
        ViewerOffset.Source head = HeadTrackers.open(camera);
        String notice = null;
        if (head != null) {
            viewer.setViewerOffsetSource(head, coupling);
        } else {
            notice = "No camera " + camera + ": the light sweeps slowly by itself. Esc exits.";
            viewer.setLightSweep(LightSweep.ellipse(viewer.lighting().light(), sweepSeconds));
        }
        ViewerWindow w = ViewerWindow.kiosk(viewer, "TRePS kiosk", notice);
        ViewCommand.closeAfter(w, exitAfter);
        try {
            w.awaitClose();
        } finally {
            if (head instanceof AutoCloseable c) c.close();
        }
        return Main.OK;
    }
}
