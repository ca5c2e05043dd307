package org.treps.cli;

import org.treps.kiosk.TrackedViewerOffset;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.treps.model.BadInputException;
import org.treps.model.CameraRig;
import org.treps.model.CameraSettings;
import org.treps.render.viewer.HeadCoupling;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSources;
import org.treps.track.FrameSource;
import org.treps.track.FusedTracker;
import org.treps.track.HeadTracker;
import org.treps.track.ReplaySet;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Option;

/** The head-tracking options of {@code view} and {@code kiosk}: where frames come from and how the head moves the view. */
final class HeadTrackingOptions {
    static final class Input {
        @Option(names = "--camera", paramLabel = "N", description = "Track the head with camera N (kiosk default: the settings file's camera, else 0);"
                + " repeat for several cameras, fused (their poses from the settings file's rig).")
        List<Integer> cameras;

        @Option(names = "--replay", paramLabel = "PATH", description = "Track the head in a recorded session (PNG frame folder or MJPEG .avi) instead of a camera;"
                + " repeat for several cameras' replays, fused.")
        List<Path> replays;
    }

    @ArgGroup(exclusive = true, multiplicity = "0..1") Input input;

    @Option(names = "--detector", paramLabel = "NAME", completionCandidates = DetectorNames.class,
            description = "${COMPLETION-CANDIDATES} (default: from the settings file, else " + DetectorNames.DEFAULT + ").")
    String detector;

    @Option(names = "--settings", paramLabel = "FILE", description = "Camera settings file (default ~/.config/treps/camera.properties).")
    Path settingsFile;

    @Option(names = "--loop", description = "With --replay: play the recording again and again (shows, soak tests).")
    boolean loop;

    @Option(names = "--replay-fps", paramLabel = "F", defaultValue = "30", description = "Frame rate of a replay folder without timestamps.csv (default ${DEFAULT-VALUE}).")
    double replayFps;

    @Option(names = "--tilt", paramLabel = "DEGREES", arity = "0..1", fallbackValue = "NaN",
            description = "Tilt the canvas as the head moves (the seed's mode): by the settings' painting rotation x/y, or DEGREES both ways (view's default).")
    Double tilt;

    @Option(names = "--off-axis", description = "A true window: off-axis projection from the tracked eye's position and distance (kiosk's default).")
    boolean offAxis;

    /** Whether the user asked for tracking (a camera or a replay). */
    boolean requested() { return input != null; }

    /** Whether several cameras (or their replays) are fused. */
    boolean several() { return count() > 1; }

    private int count() {
        if (input == null) return 0;
        return input.cameras != null ? input.cameras.size() : input.replays.size();
    }

    /** The replays given (inputs no output may replace), none for cameras. */
    Path[] replays() { return input == null || input.replays == null ? new Path[0] : input.replays.toArray(Path[]::new); }

    /**
     * Whether the head drives a true window: asked for, or by default when {@code windowByDefault} (the kiosk), and
     * always with several cameras (their fused eye is a position in metres, not one camera's tilt).
     */
    boolean window(boolean windowByDefault) {
        if (offAxis && tilt != null) throw new BadInputException("--tilt and --off-axis are two ways of coupling the head: choose one");
        if (several() && tilt != null)
            throw new BadInputException("--tilt follows one camera: several cameras' fused eye drives a true window (leave --tilt out)");
        return offAxis || several() || windowByDefault && tilt == null;
    }

    /** The largest tilt: --tilt DEGREES, else the larger of the settings' painting rotations. */
    double tiltDegrees() {
        if (tilt != null && !tilt.isNaN()) return tilt;
        CameraSettings s = settings();
        return Math.max(s.rotationX(), s.rotationY());
    }

    HeadCoupling coupling(boolean windowByDefault) {
        try {
            return new HeadCoupling(window(windowByDefault) ? HeadCoupling.DEFAULT.maxAngleDegrees() : tiltDegrees(), window(windowByDefault));
        } catch (IllegalArgumentException e) {
            throw new BadInputException("--tilt: " + e.getMessage());
        }
    }

    /**
     * Maps the tracker's events for the coupling: a window in the viewer's canvas, or the tilt by the settings'
     * rotation (or --tilt DEGREES, the same both ways).
     */
    TrackedViewerOffset couple(TrackedViewerOffset head, HeadCoupling how, java.awt.Component canvas) {
        if (how.offAxis() || several()) return head.asWindow(() -> canvas.getHeight() / (double) Math.max(1, canvas.getWidth()));
        if (tilt != null && !tilt.isNaN()) return head;   // the plain offsets, scaled by --tilt DEGREES both ways
        return head.asTilt();
    }

    /** The camera settings file read: --settings, else the default one (an input no output may replace). */
    Path settingsFileOrDefault() { return settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath(); }

    /** The user's camera settings with the options laid over them. */
    CameraSettings settings() {
        CameraSettings s = CameraSettingsFile.load(settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath());
        if (detector != null) s = s.withDetector(TrackCommand.parseDetector(detector));
        if (input != null && input.cameras != null && !several()) s = s.withCameraIndex(input.cameras.get(0));
        return s;
    }

    private boolean replaying() { return input != null && input.replays != null; }

    /** A tracker (not yet started) on the camera(s) or replay(s) asked for; a camera by default; several fused. */
    TrackedViewerOffset open() {
        if (loop && !replaying()) throw new BadInputException("--loop needs --replay PATH");
        CameraSettings s = settings();
        if (several()) return new TrackedViewerOffset(fused(s));
        HeadTracker tracker;
        Path replay = replaying() ? input.replays.get(0) : null;
        if (!replaying()) tracker = HeadTracker.forCamera(s);
        else if (loop) tracker = new HeadTracker(() -> FrameSources.loopedReplay(replay, replayFps), s);
        else tracker = HeadTracker.forReplay(replay, replayFps, s);
        return new TrackedViewerOffset(tracker);
    }

    /** Several cameras of the settings file's rig, or their replays (checked to be one session first), fused. */
    private FusedTracker fused(CameraSettings s) {
        Path file = settingsFileOrDefault();
        CameraRig rig = FusedTrack.rig(file, replaying() ? null : input.cameras, count());
        if (!replaying()) return FusedTracker.forCameras(rig, s);
        // refused here with one line, before any window opens: replays of different lengths or rates
        for (FrameSource checked : ReplaySet.open(input.replays, replayFps)) checked.close();
        if (!loop) return FusedTracker.forReplays(input.replays, replayFps, rig, s);
        List<Supplier<FrameSource>> sources = new ArrayList<>();
        for (Path p : input.replays) sources.add(() -> FrameSources.loopedReplay(p, replayFps));
        return new FusedTracker(sources, rig, s);
    }

    /** What {@link #open()} reads, for messages: "camera 0", "replay frames/ (looped)", "replays a, b fused". */
    String sourceDescription() {
        String looped = loop ? " (looped)" : "";
        if (several() && replaying()) return "replays " + String.join(", ", input.replays.stream().map(Path::toString).toList()) + " fused" + looped;
        if (several()) return "cameras " + String.join(", ", input.cameras.stream().map(String::valueOf).toList()) + " fused";
        if (replaying()) return "replay " + input.replays.get(0) + looped;
        return "camera " + settings().cameraIndex();
    }
}
