package org.treps.track;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.treps.model.BadInputException;

/**
 * A recorded MJPEG .avi, read with OpenCV's own MJPEG reader (this OpenCV build has no FFmpeg, so no mp4).
 * Timestamps are index / fps, so a replay smooths exactly like the live run; paced, frames also arrive in real
 * time, as from a camera, else as fast as they decode.
 */
public final class VideoFileSource implements FrameSource, FrameRate {
    private final Path file;
    private final VideoCapture capture;
    private final double fps;
    private final boolean paced;
    private final Pacer pacer;
    /** Where this pass's timestamps stand on the pacer's clock (a looped replay's later passes share one clock). */
    private final long clockOffset;
    private int frames;

    /** @throws BadInputException for a missing file, a non-avi container or a file the MJPEG reader cannot open */
    public VideoFileSource(Path file, double fallbackFps, boolean paced) {
        this(file, fallbackFps, paced ? new Pacer() : null, 0);
    }

    /** Paced by {@code pacer} (null: unpaced), frame timestamps counted from {@code clockOffset} on its clock. */
    VideoFileSource(Path file, double fallbackFps, Pacer pacer, long clockOffset) {
        this.paced = pacer != null;
        this.pacer = pacer;
        this.clockOffset = clockOffset;
        OpenCv.load();
        this.file = file;
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        // FrameSources sends every path that is not a folder here: a frame folder taken away (a looped replay's camera
        // unplugged) lands here too, and a kiosk's log must not call it a video
        if (!Files.exists(file)) throw new BadInputException(file, "no such video file or frame folder");
        if (!Files.isRegularFile(file)) throw new BadInputException(file, "no such video file");
        if (!name.endsWith(".avi"))
            throw new BadInputException(file, "only MJPEG .avi videos and PNG frame folders can be replayed"
                    + " (this OpenCV build cannot read mp4/mkv/mov); convert with: ffmpeg -i IN -c:v mjpeg -q:v 3 OUT.avi");
        capture = new VideoCapture(file.toString(), Videoio.CAP_OPENCV_MJPEG);
        if (!capture.isOpened()) {
            capture.release();
            throw new BadInputException(file, "not an MJPEG .avi that OpenCV's reader can open");
        }
        double reported = capture.get(Videoio.CAP_PROP_FPS);
        fps = reported > 0 && reported < 1000 ? reported : fallbackFps;
    }

    @Override public Frame next() {
        // paced, a late reader gets the newest frame that is due, not a queue of stale ones (Pacer); grab skips
        // a frame without decoding it
        while (paced && pacer.isDue(clockOffset + Math.round((frames + 1) * 1e9 / fps)) && capture.grab()) frames++;
        Mat image = new Mat();
        if (!capture.read(image) || image.empty()) {
            image.release();
            return null;
        }
        int i = frames++;
        long stamp = Math.round(i * 1e9 / fps);
        if (paced) pacer.waitUntil(clockOffset + stamp);
        return new Frame(image, i, stamp);
    }

    @Override public double fps() { return fps; }

    /** The frame count the container declares, or null when it declares none. */
    public Integer frameCount() {
        double n = capture.get(Videoio.CAP_PROP_FRAME_COUNT);
        return n > 0 ? (int) Math.round(n) : null;
    }

    @Override public String description() { return "video " + file; }

    @Override public void close() { capture.release(); }
}
