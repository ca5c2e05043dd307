package org.treps.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.io.AtomicFiles;
import org.treps.io.InputFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.Detector;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.TrackingCsv;
import org.treps.track.TrackingRun;
import org.treps.track.roomlight.RoomLightCsv;
import org.treps.track.roomlight.RoomLightMeter;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code treps track}: runs the head tracker without a viewer and writes one CSV row per frame. */
@Command(name = "track", mixinStandardHelpOptions = true,
        description = {"Track a head in a camera or a replay and write one CSV row per frame (docs/head-tracking.md).",
                "Pixel coordinates are in the camera's own (unmirrored) view unless --mirror is given."})
final class TrackCommand implements Callable<Integer> {
    static final class Input {
        @Option(names = "--camera", paramLabel = "N", description = "camera index (0 = first camera); repeat for several cameras, fused"
                + " (their poses from the settings file)") java.util.List<Integer> cameras;
        @Option(names = "--replay", paramLabel = "PATH", description = "a folder of PNG frames or an MJPEG .avi; repeat for several"
                + " cameras' replays, fused") java.util.List<Path> replays;
        Integer camera;
        Path replay;
    }

    @ArgGroup(exclusive = true, multiplicity = "1") Input input;

    @Option(names = "--detector", paramLabel = "NAME", completionCandidates = DetectorNames.class,
            description = "${COMPLETION-CANDIDATES} (default: from the settings file, else " + DetectorNames.DEFAULT + ").")
    String detector;

    @Option(names = "--csv", paramLabel = "OUT.csv", description = "write the rows here (default: standard output)") Path csv;

    @Option(names = "--room-light-csv", paramLabel = "FILE", description = "also write the room's light estimated from the frames,"
            + " one row per frame; with several cameras their lamps merged, one row per fused moment (docs/room-light.md)") Path roomLightCsv;

    @Option(names = "--size", paramLabel = "WxH", description = "camera window 640x480, 320x240 or 160x120; larger replay frames are scaled down to it")
    String size;

    @Option(names = "--eye", paramLabel = "X,Y", description = "eye point within the eye window, 0..1 each (default 0.5,0.3)") String eye;

    @Option(names = "--refine-eyes", description = "use the pupils found by BlazeFace or the eye cascade instead of the fixed eye point")
    boolean refineEyes;

    @Option(names = "--mirror", description = "mirror the frames first; pixel coordinates are then in the mirrored frame") boolean mirror;

    @Option(names = "--fps", paramLabel = "F", defaultValue = "30", description = "frame rate of a frame folder without timestamps.csv (default 30)") double fps;

    @Option(names = "--seconds", paramLabel = "S", description = "stop after this long (default: 10 s for a camera, the whole replay)")
    Double seconds;

    @Option(names = "--settings", paramLabel = "FILE", description = "camera settings file (default ~/.config/treps/camera.properties)")
    Path settingsFile;

    @Override public Integer call() {
        int several = input.cameras != null ? input.cameras.size() : input.replays.size();
        if (several > 1) return new FusedTrack(this).call();
        input.camera = input.cameras == null ? null : input.cameras.get(0);
        input.replay = input.replays == null ? null : input.replays.get(0);
        CameraSettings s = CameraSettingsFile.load(settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath());
        if (detector != null) s = s.withDetector(parseDetector(detector));
        WindowSize window = size == null ? null : WindowSize.parse(size);
        if (window != null) s = s.withWindowSize(window);
        if (eye != null) s = withEye(s, eye);
        if (input.camera != null) s = s.withCameraIndex(input.camera);
        s = s.withMirror(mirror).withRefineEyes(refineEyes || s.refineEyes());
        double limit = seconds != null ? seconds : input.camera != null ? 10 : Double.POSITIVE_INFINITY;
        for (Path out : new Path[] {csv, roomLightCsv})
            if (out != null && Files.exists(out) && !Files.isRegularFile(out)) throw new BadInputException(out, "is not a file");
        if (csv != null && roomLightCsv != null && InputFiles.same(csv, roomLightCsv))
            throw new BadInputException(roomLightCsv, "is also the --csv file: give the two outputs different names");
        Path[] inputs = inputs();
        WindowSize fit = input.replay != null ? window : null;
        CameraSettings settings = s;
        try (FrameSource source = input.camera != null ? FrameSources.camera(s) : FrameSources.replay(input.replay, fps, false)) {
            // each output is written beside its target and moved into place at the end; standard output without --csv
            withOutput(csv, inputs, rows -> withOutput(roomLightCsv, inputs, light -> write(source, settings, fit, limit, rows, light)));
        }
        return Main.OK;
    }

    /** The replay (and, a folder, every file in it: frames, timestamps.csv) and the settings file: no output may replace one. */
    private Path[] inputs() {
        InputFiles in = InputFiles.of(input.replay, settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath());
        if (input.replay != null && Files.isDirectory(input.replay)) {
            try (java.util.stream.Stream<Path> files = Files.list(input.replay)) {
                in = in.and(files.filter(Files::isRegularFile).toArray(Path[]::new));
            } catch (IOException e) {
                throw new BadInputException(input.replay, "cannot list the replay's frames (" + e.getMessage() + ")", e);
            }
        }
        return in.toArray();
    }

    /** Runs {@code body} with a writer onto {@code target} written atomically, or with null when there is no target. */
    static void withOutput(Path target, Path[] inputs, java.util.function.Consumer<Writer> body) {
        if (target == null) {
            body.accept(null);
            return;
        }
        AtomicFiles.write(target, temp -> {
            try (Writer out = Files.newBufferedWriter(temp, StandardCharsets.UTF_8)) {
                body.accept(out);
            }
        }, inputs);
    }

    /** The tracking rows onto {@code rows} (standard output when null) and, when {@code light} is not null, the room light's. */
    private static void write(FrameSource source, CameraSettings s, WindowSize fit, double limit, Writer rows, Writer light) {
        PrintWriter stdout = rows == null ? new PrintWriter(System.out, false, StandardCharsets.UTF_8) : null;
        Writer out = rows != null ? rows : stdout;
        RoomLightMeter meter = light == null ? null : new RoomLightMeter(() -> s);
        try {
            out.write(TrackingCsv.HEADER + "\n");
            if (light != null) light.write(RoomLightCsv.HEADER + "\n");
            TrackingRun.track(source, s, fit, limit, e -> line(out, TrackingCsv.row(e)), frame -> {
                if (meter == null) return;
                meter.accept(frame);
                line(light, RoomLightCsv.row(frame.index(), meter.latest()));
            });
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void line(Writer out, String row) {
        try {
            out.write(row + "\n");
        } catch (IOException x) {
            throw new UncheckedIOException(x);
        }
    }

    static Detector parseDetector(String name) {
        try {
            return Detector.valueOf(name.trim().toUpperCase(Locale.ROOT).replace('-', '_'));
        } catch (IllegalArgumentException e) {
            throw new BadInputException("--detector " + name + " is not one of "
                    + String.join(", ", java.util.Arrays.stream(Detector.values()).map(Detector::cliName).toList()));
        }
    }

    private static CameraSettings withEye(CameraSettings s, String text) {
        String[] p = text.split(",");
        try {
            if (p.length != 2) throw new NumberFormatException();
            return s.withEyePosition(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()));
        } catch (NumberFormatException e) {
            throw new BadInputException("--eye " + text + " is not X,Y with two numbers from 0 to 1 (e.g. 0.5,0.3)");
        }
    }
}
