package org.treps.track;

import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.model.CameraSettings;

/** Opens the frame source a user names: a camera index or a replay path (frame folder or .avi). */
public final class FrameSources {
    private FrameSources() {}

    public static FrameSource camera(CameraSettings settings) {
        return new CameraSource(settings.cameraIndex(), settings.windowSize());
    }

    /** A folder of PNG frames or an MJPEG .avi; {@code fps} is a folder's rate and stands in for a video that reports none;
     * paced, frames arrive in real time. */
    public static FrameSource replay(Path path, double fps, boolean paced) {
        return Files.isDirectory(path) ? new ImageSequenceSource(path, fps, paced) : new VideoFileSource(path, fps, paced);
    }

    /**
     * A replay played again and again in real time ({@code --replay PATH --loop}) on one clock: each pass's frames are
     * due where the last pass's ended, so a reader that fell behind skips to the newest due frame across passes too
     * (a pacer restarted at each pass would let the backlog grow by a pass's lateness each time round).
     */
    public static LoopingSource loopedReplay(Path path, double fps) {
        Pacer clock = new Pacer();
        return new LoopingSource(offset -> Files.isDirectory(path) ? new ImageSequenceSource(path, fps, clock, offset)
                : new VideoFileSource(path, fps, clock, offset));
    }
}
