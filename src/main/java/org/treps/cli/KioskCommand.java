package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.io.InputFiles;
import org.treps.model.BadInputException;
import org.treps.model.RoomLight;
import org.treps.render.RoomLighting;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.GlTempFiles;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ScaledScreen;
import org.treps.kiosk.KioskCrashLog;
import org.treps.kiosk.KioskLock;
import org.treps.kiosk.KioskLog;
import org.treps.kiosk.KioskRoomLight;
import org.treps.kiosk.KioskRun;
import org.treps.kiosk.KioskSettings;
import org.treps.kiosk.KioskShutdown;
import org.treps.kiosk.KioskStatus;
import org.treps.kiosk.TrackedViewerOffset;
import org.treps.render.viewer.Viewers;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code treps kiosk}: full screen for a gallery wall; the head tracker or a slow light sweep drives it. It heals
 * itself (a lost camera is re-opened until it answers), logs to a rotating file, can write a status file for
 * monitoring, and locked, only the exit chord or SIGTERM ends it (docs/kiosk.md).
 */
@Command(name = "kiosk", mixinStandardHelpOptions = true,
        description = "Show the lit canvas full screen, cursor hidden; Esc exits (locked: only the exit chord or SIGTERM)."
                + " Without a camera the light sweeps slowly, and the camera is re-opened every few seconds.")
final class KioskCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--sweep-seconds", paramLabel = "S", defaultValue = "40", description = "Period of the automatic light sweep (default ${DEFAULT-VALUE}).")
    double sweepSeconds;

    @Option(names = "--locked", negatable = true, description = "Ignore Esc, other keys, window-close requests and mouse buttons;"
            + " exit only on the exit chord or SIGTERM (default: the kiosk settings file, else off).")
    Boolean locked;

    @Option(names = "--exit-chord", paramLabel = "KEYS", description = "The keys that end a locked kiosk (default: the kiosk settings file, else "
            + KioskLock.Chord.DEFAULT + ").")
    String exitChord;

    @Option(names = "--log-file", paramLabel = "FILE", description = "The kiosk's log, rotated at 1 MB, 4 old files kept"
            + " (default: the kiosk settings file, else ~/.local/state/treps/kiosk.log).")
    Path logFile;

    @Option(names = "--status-file", paramLabel = "FILE", description = "Rewrite a small JSON status (uptime, fps, tracking, visitors"
            + " in the last hour) here every 10 s and when tracking turns on or off.")
    Path statusFile;

    @Option(names = "--kiosk-settings", paramLabel = "FILE", description = "Kiosk settings file (default ~/.config/treps/kiosk.properties).")
    Path settingsFile;

    @Option(names = "--room-light", paramLabel = "on|off", defaultValue = "off", description = "Light the painting with the room's"
            + " lamps, estimated from the camera's frames (docs/room-light.md); L or the F10 menu turns it on and off (default ${DEFAULT-VALUE}).")
    String roomLight;

    @Option(names = "--exit-after", hidden = true, paramLabel = "SECONDS")
    Double exitAfter;

    @Option(names = "--render-scale", paramLabel = "screen|auto|F", defaultValue = "screen",
            description = "screen: Java 3D draws on screen at full size (default); auto: frames are drawn smaller when they run late"
                    + " for 30 fps and scaled to the screen, full size when the view rests; F (0.25..1): always at that scale.")
    String renderScale;

    @Option(names = "--quality-after", hidden = true, paramLabel = "SECONDS",
            description = "With a render scale: log the scale and its SSIM against a full-size frame after so many seconds (benchmarks).")
    Double qualityAfter;

    @Option(names = "--status-every", hidden = true, paramLabel = "SECONDS", defaultValue = "10", description = "How often the status file is rewritten (tests).")
    double statusEvery;

    @Mixin LightingMixin light;

    @Mixin LinearLightOption linearLight;

    @Mixin ReliefOptions relief;

    @Mixin HeadTrackingOptions tracking;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() throws Exception {
        // first of all: a SIGTERM during the surface build or the camera wait exits 0 too, not 143
        try (KioskShutdown shutdown = KioskShutdown.onTerm()) {
            try {
                return kiosk(shutdown);
            } finally {
                // a run that failed half-way still stops what it started, the renderer above all, before the JVM exits
                shutdown.stop("the kiosk could not go on");
            }
        }
    }

    private int kiosk(KioskShutdown shutdown) throws InterruptedException {
        boolean roomLightOn = onOff("--room-light", roomLight);   // a bad value is the user's first thing to hear
        ViewCommand.requireDisplay("kiosk");
        GlTempFiles.deleteOnExit();   // a kiosk restarted daily must leave the temp folder as it found it
        Path settings = settingsFile != null ? settingsFile : KioskSettings.defaultPath();
        KioskSettings file = KioskSettings.load(settings);
        boolean lockedMode = locked != null ? locked : file.locked();
        KioskLock.Chord chord = KioskLock.Chord.parse(exitChord != null ? exitChord : file.exitChord());
        if (!(statusEvery > 0)) throw new CommandLine.ParameterException(spec.commandLine(), "--status-every must be positive");
        HeadCoupling coupling = tracking.coupling(true);
        // the tracker is made (not started) before anything slow: a bad rig or mismatched replays are refused at once
        TrackedViewerOffset opened = tracking.open();
        PaintingSurfaces.Surface surface = maps.surface();
        Path log = logFile != null ? logFile : file.logFile(), status = statusFile != null ? statusFile : file.statusFile();
        // the log is appended to and the status rewritten: neither may be the painting, a map or a settings file
        InputFiles inputs = surface.inputs().and(settings, tracking.settingsFileOrDefault()).and(tracking.replays());
        inputs.refuse(log);
        if (status != null) inputs.refuse(status);   // no status file unless asked for
        String source = tracking.sourceDescription();
        // --quiet: the kiosk's event lines go to its log file only (an error that ends the run still reaches stderr)
        KioskLog kioskLog = KioskLog.open(log, Verbosity.quiet ? new java.io.PrintWriter(java.io.Writer.nullWriter()) : spec.commandLine().getErr());
        shutdown.add(KioskShutdown.Stage.LOG, () -> {
            kioskLog.info("kiosk stopped: " + shutdown.reason());
            kioskLog.close();
        });
        kioskLog.info("kiosk started: " + maps.title() + ", " + light.shading() + " shading, " + source + (lockedMode ? ", locked (exit: "
                + chord.text() + " or SIGTERM)" : "") + ", pid " + ProcessHandle.current().pid());
        KioskCrashLog.report(kioskLog);
        Double scale = parseRenderScale();
        org.treps.render.Lighting lighting = light.lighting().withLinearLight(linearLight.on(surface.capture()));
        java.awt.Rectangle screen = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice().getDefaultConfiguration().getBounds();
        CanvasViewer viewer = Viewers.create(light.shading(), scale == null ? Canvases.onScreen() : Canvases.offScreen(screen.width, screen.height),
                surface.colour(), surface.normals(), relief.maps(surface.heights(), surface.chainDepth()), relief.relief(null),
                // the room may have up to four lamps, and a viewer's light count is fixed when it is built
                roomLightOn ? RoomLighting.withSlots(lighting, RoomLight.MAX_LAMPS) : lighting, kioskLog::info);
        shutdown.add(KioskShutdown.Stage.SCREEN, viewer);
        ScaledScreen scaled = scale == null ? null : scale.isNaN() ? ScaledScreen.auto(viewer) : ScaledScreen.fixed(viewer, scale);
        TrackedViewerOffset head = tracking.couple(opened, coupling, scaled != null ? scaled.component() : viewer.canvas());
        KioskRoomLight.attach(viewer, head.tracker(), roomLightOn, kioskLog);   // off, the L key can still turn it on
        new KioskRun(lockedMode, chord, sweepSeconds, file.retrySeconds(), Math.round(statusEvery * 1000), exitAfter)
                .run(viewer, scaled, qualityAfter, coupling, head, source, kioskLog, new KioskStatus(status, source, lockedMode),
                        inputs.and(log, status), shutdown);
        return Main.OK;
    }

    static boolean onOff(String option, String value) {
        return switch (value.trim().toLowerCase(java.util.Locale.ROOT)) {
            case "on" -> true;
            case "off" -> false;
            default -> throw new BadInputException(option + " " + value + " is not on or off");
        };
    }

    /** --render-scale: null for the on-screen canvas, NaN for auto, else the fixed scale. */
    private Double parseRenderScale() {
        String v = renderScale.trim().toLowerCase(java.util.Locale.ROOT);
        if (v.equals("screen")) return null;
        if (v.equals("auto")) return Double.NaN;
        try {
            double f = Double.parseDouble(v);
            if (f >= 0.25 && f <= 1) return f;
        } catch (NumberFormatException e) {
            // the message below says what is accepted
        }
        throw new CommandLine.ParameterException(spec.commandLine(), "--render-scale '" + renderScale + "': need screen, auto or a scale from 0.25 to 1");
    }
}
