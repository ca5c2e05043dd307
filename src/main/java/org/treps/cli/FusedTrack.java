package org.treps.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.treps.io.InputFiles;
import org.treps.model.BadInputException;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;
import org.treps.model.RigCamera;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSource;
import org.treps.track.FrameSources;
import org.treps.track.FusedCsv;
import org.treps.track.MultiTrackingRun;
import org.treps.track.ReplaySet;
import org.treps.track.roomlight.RigRoomLightMeter;
import org.treps.track.roomlight.RoomLightCsv;

/** {@code treps track} with several --replay or --camera: the cameras of the settings file's rig, fused (docs/head-tracking.md). */
final class FusedTrack {
    private final TrackCommand c;

    FusedTrack(TrackCommand c) { this.c = c; }

    int call() {
        Path file = c.settingsFile != null ? c.settingsFile : CameraSettingsFile.defaultPath();
        CameraSettings s = CameraSettingsFile.load(file);
        if (c.detector != null) s = s.withDetector(TrackCommand.parseDetector(c.detector));
        s = s.withMirror(c.mirror).withRefineEyes(c.refineEyes || s.refineEyes());
        boolean live = c.input.cameras != null;
        int n = live ? c.input.cameras.size() : c.input.replays.size();
        CameraRig rig = rig(file, live ? c.input.cameras : null, n);
        for (Path out : new Path[] {c.csv, c.roomLightCsv})
            if (out != null && Files.exists(out) && !Files.isRegularFile(out)) throw new BadInputException(out, "is not a file");
        if (c.csv != null && c.roomLightCsv != null && InputFiles.same(c.csv, c.roomLightCsv))
            throw new BadInputException(c.roomLightCsv, "is also the --csv file: give the two outputs different names");
        WindowSize fit = c.size == null ? null : WindowSize.parse(c.size);
        double limit = c.seconds != null ? c.seconds : live ? 10 : Double.POSITIVE_INFINITY;
        InputFiles in = InputFiles.of(file);
        if (!live) for (Path p : c.input.replays) in = in.and(replayFiles(p));
        Path[] inputs = in.toArray();
        List<FrameSource> sources = new ArrayList<>();
        try {
            if (live) for (RigCamera r : rig.cameras()) sources.add(FrameSources.camera(r.applyTo(s)));
            else sources.addAll(ReplaySet.open(c.input.replays, c.fps));
            CameraRig cameras = rig;
            CameraSettings settings = s;
            // a replay's room light is smoothed on its frames' clock, as one camera's is; live cameras on the JVM's
            long[] clock = {0};
            RigRoomLightMeter meter = c.roomLightCsv == null ? null
                    : live ? new RigRoomLightMeter(rig, () -> true) : new RigRoomLightMeter(rig, () -> true, () -> clock[0]);
            TrackCommand.withOutput(c.csv, inputs, rows -> TrackCommand.withOutput(c.roomLightCsv, inputs, light -> {
                PrintWriter stdout = rows == null ? new PrintWriter(System.out, false, StandardCharsets.UTF_8) : null;
                write(sources, cameras, settings, fit, limit, rows != null ? rows : stdout, light, meter, clock);
                if (stdout != null) stdout.flush();
            }));
        } finally {
            for (FrameSource f : sources) f.close();
        }
        return Main.OK;
    }

    /**
     * The settings file's rig for {@code n} cameras or replays given on the command line, in the file's order: with
     * {@code cameras} (live), each pose on the device the command line names. One line naming the file when the
     * counts differ, a camera is named twice, or the rig is bad (two cameras with one pose, one facing away).
     */
    static CameraRig rig(Path file, List<Integer> cameras, int n) {
        CameraRig rig = CameraSettingsFile.loadRig(file);
        boolean live = cameras != null;
        if (rig.size() != n)
            throw new BadInputException(file, "describes " + rig.size() + " camera" + (rig.size() == 1 ? "" : "s") + " (cameras.count) but "
                    + n + (live ? " --camera" : " --replay") + " were given: one per camera, in the file's order");
        if (!live) return rig;
        if (cameras.stream().distinct().count() < n)
            throw new BadInputException("--camera " + cameras + " names a camera twice: each camera is one pose");
        List<RigCamera> cams = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            RigCamera r = rig.get(i);
            cams.add(new RigCamera(cameras.get(i), r.fovDegrees(), r.windowSize(), r.pose()));
        }
        return new CameraRig(cams);
    }

    /** The fused rows onto {@code out} and, when {@code light} is not null, the rig's room light, one row per fused moment. */
    private static void write(List<FrameSource> sources, CameraRig rig, CameraSettings s, WindowSize fit, double limit, Writer out,
                              Writer light, RigRoomLightMeter meter, long[] clock) {
        line(out, FusedCsv.HEADER);
        if (light != null) line(light, RoomLightCsv.RIG_HEADER);
        MultiTrackingRun.track(sources, rig, s, fit, limit, e -> {
            line(out, FusedCsv.row(e));
            if (light != null) line(light, RoomLightCsv.rigRow(e.frameIndex(), meter.latest(), meter.latestMeasured()));
        }, (frame, camera) -> {
            if (meter == null) return;
            clock[0] = frame.timestampNanos();
            meter.accept(frame, camera);
        });
    }

    private static void line(Writer out, String row) {
        try {
            out.write(row + "\n");
        } catch (IOException x) {
            throw new UncheckedIOException(x);
        }
    }

    private static Path[] replayFiles(Path replay) {
        if (!Files.isDirectory(replay)) return new Path[] {replay};
        try (java.util.stream.Stream<Path> files = Files.list(replay)) {
            return java.util.stream.Stream.concat(java.util.stream.Stream.of(replay), files.filter(Files::isRegularFile)).toArray(Path[]::new);
        } catch (IOException e) {
            throw new BadInputException(replay, "cannot list the replay's frames (" + e.getMessage() + ")", e);
        }
    }
}
