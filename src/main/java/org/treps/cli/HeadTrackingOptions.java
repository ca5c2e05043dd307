package org.treps.cli;

import org.treps.kiosk.TrackedViewerOffset;
import java.nio.file.Path;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.render.viewer.HeadCoupling;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSources;
import org.treps.track.HeadTracker;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Option;

/** The head-tracking options of {@code view} and {@code kiosk}: where frames come from and how the head moves the view. */
final class HeadTrackingOptions {
    static final class Input {
        @Option(names = "--camera", paramLabel = "N", description = "Track the head with camera N (kiosk default: the settings file's camera, else 0).")
        Integer camera;

        @Option(names = "--replay", paramLabel = "PATH", description = "Track the head in a recorded session (PNG frame folder or MJPEG .avi) instead of a camera.")
        Path replay;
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

    /** Whether the head drives a true window: asked for, or by default when {@code windowByDefault} (the kiosk). */
    boolean window(boolean windowByDefault) {
        if (offAxis && tilt != null) throw new BadInputException("--tilt and --off-axis are two ways of coupling the head: choose one");
        return offAxis || windowByDefault && tilt == null;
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
        if (how.offAxis()) return head.asWindow(() -> canvas.getHeight() / (double) Math.max(1, canvas.getWidth()));
        if (tilt != null && !tilt.isNaN()) return head;   // the plain offsets, scaled by --tilt DEGREES both ways
        return head.asTilt();
    }

    /** The camera settings file read: --settings, else the default one (an input no output may replace). */
    Path settingsFileOrDefault() { return settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath(); }

    /** The user's camera settings with the options laid over them. */
    CameraSettings settings() {
        CameraSettings s = CameraSettingsFile.load(settingsFile != null ? settingsFile : CameraSettingsFile.defaultPath());
        if (detector != null) s = s.withDetector(TrackCommand.parseDetector(detector));
        if (input != null && input.camera != null) s = s.withCameraIndex(input.camera);
        return s;
    }

    private boolean replaying() { return input != null && input.replay != null; }

    /** A tracker (not yet started) on the camera or replay asked for; a camera by default. */
    TrackedViewerOffset open() {
        if (loop && !replaying()) throw new BadInputException("--loop needs --replay PATH");
        CameraSettings s = settings();
        HeadTracker tracker;
        if (!replaying()) tracker = HeadTracker.forCamera(s);
        else if (loop) tracker = new HeadTracker(() -> FrameSources.loopedReplay(input.replay, replayFps), s);
        else tracker = HeadTracker.forReplay(input.replay, replayFps, s);
        return new TrackedViewerOffset(tracker);
    }

    /** What {@link #open()} reads, for messages: "camera 0", "replay frames/ (looped)". */
    String sourceDescription() {
        if (replaying()) return "replay " + input.replay + (loop ? " (looped)" : "");
        return "camera " + settings().cameraIndex();
    }
}
