package org.treps.cli;

import org.treps.kiosk.TrackedViewerOffset;
import java.io.PrintWriter;
import java.util.function.Consumer;
import java.util.concurrent.Callable;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code treps view}: the lit canvas in a window (Java 3D). */
@Command(name = "view", mixinStandardHelpOptions = true,
        description = "Show the lit canvas in a window: mouse moves the light, drag orbits, R resets, Esc closes.")
final class ViewCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--window", paramLabel = "WxH", defaultValue = "1280x800", description = "Largest window size; the canvas's aspect is kept (default ${DEFAULT-VALUE}).")
    String window;

    @Option(names = "--exit-after", hidden = true, paramLabel = "SECONDS", description = "Close by itself after this long (demos, tests); with --live, this long after the build finished.")
    Double exitAfter;

    @Option(names = "--live", description = "Open the window at once and show the lit surface growing while PAINTING builds.")
    boolean live;

    @Mixin LightingMixin light;

    @Option(names = "--view-state", paramLabel = "FILE.json",
            description = "Where F5 saves the view state (and FILE.png, the snapshot) and F9 restores it; if FILE exists the viewer starts in that state "
                    + "(its shader, lights, mode, relief and zoom/pan win over the options). Default: treps-view.json here.")
    java.nio.file.Path viewState;

    @Mixin ReliefOptions relief;

    @Mixin LinearLightOption linearLight;

    @Mixin HeadTrackingOptions tracking;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() throws InterruptedException {
        requireDisplay("view");
        HeadCoupling coupling = tracking.coupling(false);
        // made (not started) before the window: a bad rig or mismatched replays are refused at once
        TrackedViewerOffset opened = tracking.requested() ? tracking.open() : null;
        SurfaceOptions.LiveStart start = live ? maps.live() : null;
        PaintingSurfaces.Surface surface = live
                ? new PaintingSurfaces.Surface(start.painting().colour(), NormalMap.flat(start.painting().width(), start.painting().height()), null, null, org.treps.io.InputFiles.of(start.painting()))
                : maps.surface();
        int[] max = LightOptions.size(window);
        double scale = Math.min((double) max[0] / surface.colour().width(), (double) max[1] / surface.colour().height());
        PrintWriter err = spec.commandLine().getErr();
        org.treps.render.viewer.ViewState saved = viewState != null && java.nio.file.Files.exists(viewState)
                ? org.treps.render.viewer.ViewState.read(viewState) : null;
        CanvasViewer viewer = Viewers.create(saved != null ? saved.shading() : light.shading(), Canvases.onScreen(), surface.colour(), surface.normals(),
                relief.maps(surface.heights(), surface.chainDepth()), relief.relief(null), (saved != null ? saved.lighting() : light.lighting()).withLinearLight(linearLight.on(surface.capture())),
                notice -> err.println("treps: " + notice));
        java.util.concurrent.CompletableFuture<Void> built = live ? LiveBuild.start(start, viewer, err) : null;
        TrackedViewerOffset head = opened != null ? tracking.couple(opened, coupling, viewer.canvas()) : null;
        // the camera's frames can light the canvas too: the L key turns the room light on (docs/room-light.md)
        if (head != null) org.treps.kiosk.KioskRoomLight.attach(viewer, head.tracker(), false);
        try {
            if (head != null) {
                viewer.setViewerOffsetSource(head, coupling);
                Consumer<String> off = failure -> {
                    viewer.setViewerOffsetSource(null, coupling);
                    say(err, TrackedViewerOffset.trackingOff(failure, MOUSE));
                };
                String failure = head.start(TrackedViewerOffset.CAMERA_WAIT_SECONDS, off);
                if (failure != null) off.accept(failure);
            }
            // F5 writes the state and a PNG beside it: never over what this viewer shows or reads
            org.treps.io.InputFiles inputs = surface.inputs().and(tracking.settingsFileOrDefault()).and(tracking.replays());
            ViewerWindow w = ViewerWindow.open(viewer, "TRePS - " + maps.title(), (int) (surface.colour().width() * scale), (int) (surface.colour().height() * scale),
                    controls -> {
                        if (viewState != null) controls.setStateFile(viewState);
                        controls.setMessages(line -> say(err, line.replaceFirst("^treps: ", "")));
                        controls.setInputs(inputs);
                    });
            if (saved != null) saved.applyTo(viewer);
            if (built != null && exitAfter != null) built.whenComplete((v, e) -> closeAfter(w, exitAfter));
            else closeAfter(w, exitAfter);
            w.awaitClose();
        } finally {
            if (head != null) head.close();
        }
        return Main.OK;
    }

    private static final String MOUSE = "the mouse moves the light";

    static void say(PrintWriter err, String line) {
        err.println("treps: " + line);
        err.flush();
    }

    static void requireDisplay(String command) {
        if (!Canvases.displayAvailable())
            throw new BadInputException("treps " + command + " needs a display (no X server found); use treps render for headless output");
    }

    static void closeAfter(ViewerWindow w, Double seconds) {
        if (seconds == null) return;
        Thread t = new Thread(() -> {
            try {
                Thread.sleep((long) (seconds * 1000));
            } catch (InterruptedException e) {
                return;
            }
            java.awt.EventQueue.invokeLater(w::close);
        }, "treps-exit-after");
        t.setDaemon(true);
        t.start();
    }
}
