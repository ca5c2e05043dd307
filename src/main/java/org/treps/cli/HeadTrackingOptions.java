package org.treps.cli;

import java.nio.file.Path;
import org.treps.model.BadInputException;
import org.treps.model.CameraSettings;
import org.treps.render.viewer.HeadCoupling;
import org.treps.track.CameraSettingsFile;
import org.treps.track.FrameSources;
import org.treps.track.HeadTracker;
import org.treps.track.LoopingSource;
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

    @Option(names = "--detector", paramLabel = "NAME", description = "haar, haar-alt2, profile, lbp, blazeface or blazeface-full (default: from the settings file, else blazeface-full).")
    String detector;

    @Option(names = "--settings", paramLabel = "FILE", description = "Camera settings file (default ~/.config/treps/camera.properties).")
    Path settingsFile;

    @Option(names = "--loop", description = "With --replay: play the recording again and again (shows, soak tests).")
    boolean loop;

    @Option(names = "--replay-fps", paramLabel = "F", defaultValue = "30", description = "Frame rate of a replay folder without timestamps.csv (default ${DEFAULT-VALUE}).")
    double replayFps;

    @Option(names = "--tilt", paramLabel = "DEGREES", defaultValue = "15", description = "Largest canvas tilt the head drives (default ${DEFAULT-VALUE}).")
    double tilt;

    @Option(names = "--off-axis", description = "Head-coupled off-axis projection instead of tilting the canvas.")
    boolean offAxis;

    /** Whether the user asked for tracking (a camera or a replay). */
    boolean requested() { return input != null; }

    HeadCoupling coupling() {
        try {
            return new HeadCoupling(tilt, offAxis);
        } catch (IllegalArgumentException e) {
            throw new BadInputException("--tilt: " + e.getMessage());
        }
    }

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
        else if (loop) tracker = new HeadTracker(() -> new LoopingSource(() -> FrameSources.replay(input.replay, replayFps, true)), s);
        else tracker = HeadTracker.forReplay(input.replay, replayFps, s);
        return new TrackedViewerOffset(tracker);
    }

    /** What {@link #open()} reads, for messages: "camera 0", "replay frames/ (looped)". */
    String sourceDescription() {
        if (replaying()) return "replay " + input.replay + (loop ? " (looped)" : "");
        return "camera " + settings().cameraIndex();
    }
}
