package org.treps.track;

import java.util.function.Consumer;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.treps.model.CameraSettings;
import org.treps.model.CameraSettings.WindowSize;

/**
 * Synchronous runs for the command line: track a source frame by frame on the calling thread, or record it.
 * (The viewer uses {@link HeadTracker}, which runs the same {@link FrameProcessor} on its own thread.)
 */
public final class TrackingRun {
    private TrackingRun() {}

    /**
     * Tracks until the source ends or {@code maxSeconds} of source time have passed.
     *
     * @param fit when not null, frames larger than this window are scaled down to fit it first
     * @return the number of frames processed
     */
    public static int track(FrameSource source, CameraSettings settings, WindowSize fit, double maxSeconds, Consumer<TrackingEvent> out) {
        return track(source, settings, fit, maxSeconds, out, frame -> {});
    }

    /**
     * As above; {@code frames} also sees every frame (after fitting, in camera orientation) once it is tracked, and
     * must neither keep nor change it.
     */
    public static int track(FrameSource source, CameraSettings settings, WindowSize fit, double maxSeconds, Consumer<TrackingEvent> out,
                            Consumer<Frame> frames) {
        int n = 0;
        try (FrameProcessor processor = new FrameProcessor(settings)) {
            double start = Double.NaN;
            for (Frame raw = source.next(); raw != null; raw = source.next()) {
                Frame frame = fit == null ? raw : fitted(raw, fit);
                try {
                    if (Double.isNaN(start)) start = frame.seconds();
                    if (frame.seconds() - start > maxSeconds) break;
                    out.accept(processor.process(frame));
                    frames.accept(frame);
                    n++;
                } finally {
                    raw.close();
                    frame.close(); // a second release of the same Mat is harmless
                }
            }
        }
        return n;
    }

    /**
     * Records until the source ends or {@code maxSeconds} of source time have passed.
     *
     * @return frames per second of the recording
     */
    public static double record(FrameSource source, Recorder recorder, double maxSeconds, Consumer<Integer> progress) {
        long first = -1, last = -1;
        for (Frame next = source.next(); next != null; next = source.next()) {
            try (Frame frame = next) {
                if (first < 0) first = frame.timestampNanos();
                if ((frame.timestampNanos() - first) / 1e9 > maxSeconds) break;
                recorder.write(frame);
                last = frame.timestampNanos();
                progress.accept(recorder.frameCount());
            }
        }
        return recorder.fps(last);
    }

    /** The frame scaled down (aspect kept) to fit {@code window}, or a copy when it already fits. */
    static Frame fitted(Frame frame, WindowSize window) {
        double scale = Math.min(1.0, Math.min(window.width / (double) frame.width(), window.height / (double) frame.height()));
        Mat out = new Mat();
        if (scale < 1) Imgproc.resize(frame.image(), out, new Size(Math.round(frame.width() * scale), Math.round(frame.height() * scale)), 0, 0, Imgproc.INTER_AREA);
        else frame.image().copyTo(out);
        return new Frame(out, frame.index(), frame.timestampNanos());
    }
}
