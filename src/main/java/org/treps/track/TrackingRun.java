package org.treps.track;

import java.util.ArrayList;
import java.util.List;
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

    /**
     * Records several cameras in step until one ends or {@code maxSeconds} have passed: each moment takes the next frame
     * of every source in turn and gives all of them the first camera's capture time, so the folders replay frame for
     * frame together (same length, same timestamps.csv) as the several-camera tracker expects.
     *
     * @return the largest spread of the cameras' own capture times within one moment, seconds (how far apart "in step" was)
     */
    public static double recordInStep(List<FrameSource> sources, List<? extends Recorder> recorders, double maxSeconds, Consumer<Integer> progress) {
        long first = -1;
        long[] firstOwn = new long[sources.size()];
        double spread = 0;
        while (true) {
            List<Frame> moment = new ArrayList<>();
            try {
                for (FrameSource s : sources) {
                    Frame f = s.next();
                    if (f == null) return spread;
                    moment.add(f);
                }
                long shared = moment.get(0).timestampNanos();
                if (first < 0) {
                    first = shared;
                    for (int i = 0; i < moment.size(); i++) firstOwn[i] = moment.get(i).timestampNanos();
                }
                if ((shared - first) / 1e9 > maxSeconds) return spread;
                long lo = Long.MAX_VALUE, hi = Long.MIN_VALUE;
                for (int i = 0; i < moment.size(); i++) {
                    long own = moment.get(i).timestampNanos() - firstOwn[i];
                    lo = Math.min(lo, own);
                    hi = Math.max(hi, own);
                    recorders.get(i).write(new Frame(moment.get(i).image(), moment.get(i).index(), shared));
                }
                spread = Math.max(spread, (hi - lo) / 1e9);
                progress.accept(recorders.get(0).frameCount());
            } finally {
                for (Frame f : moment) f.close();
            }
        }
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
