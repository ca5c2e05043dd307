package org.treps.track;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.treps.model.BadInputException;

/**
 * A folder of frames (0000.png, 0001.png, ... in name order), as written by {@code treps record}, or of JPEG frames
 * (0000.jpg, ...: what an MJPEG webcam delivers, a quarter of the size of the same frames as PNG).
 * Timestamps come from the folder's timestamps.csv when it has one (a recorded session replays with its real,
 * uneven timing), else index / fps. When paced, next() waits so frames arrive at their times in real time, as
 * from a camera; unpaced, frames come as fast as they decode (tests, CSV runs).
 */
public final class ImageSequenceSource implements FrameSource, FrameRate {
    private final Path folder;
    private final List<Path> files;
    private final double fps;
    private final long[] stamps;
    private final boolean paced;
    private final Pacer pacer;
    /** Where this pass's timestamps stand on the pacer's clock (a looped replay's later passes share one clock). */
    private final long clockOffset;
    private int next;

    /** @throws BadInputException when the folder is missing or holds no PNG or JPEG frames */
    public ImageSequenceSource(Path folder, double fps, boolean paced) {
        this(folder, fps, paced ? new Pacer() : null, 0);
    }

    /** Paced by {@code pacer} (null: unpaced), frame timestamps counted from {@code clockOffset} on its clock. */
    ImageSequenceSource(Path folder, double fps, Pacer pacer, long clockOffset) {
        this.paced = pacer != null;
        this.pacer = pacer;
        this.clockOffset = clockOffset;
        OpenCv.load();
        if (!(fps > 0 && fps <= 1000)) throw new BadInputException("replay frame rate " + fps + " is out of range (more than 0, at most 1000)");
        if (!Files.isDirectory(folder)) throw new BadInputException(folder, "no such frame folder");
        try (Stream<Path> list = Files.list(folder)) {
            files = list.filter(ImageSequenceSource::isFrame).sorted().toList();
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list frame folder: " + e.getMessage(), e);
        }
        if (files.isEmpty()) throw new BadInputException(folder, "frame folder holds no .png frames (nor .jpg)");
        this.folder = folder;
        long[] recorded = readTimestamps(folder.resolve("timestamps.csv"), files.size());
        if (recorded != null) {
            stamps = recorded;
            long span = recorded[recorded.length - 1] - recorded[0];
            this.fps = recorded.length > 1 && span > 0 ? (recorded.length - 1) / (span / 1e9) : fps;
        } else {
            stamps = new long[files.size()];
            for (int i = 0; i < stamps.length; i++) stamps[i] = Math.round(i * 1e9 / fps);
            this.fps = fps;
        }
    }

    private static boolean isFrame(Path p) {
        String name = p.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".png") || name.endsWith(".jpg") || name.endsWith(".jpeg");
    }

    /** The times of {@code treps record}'s timestamps.csv in nanoseconds, or null when the folder has none. */
    private static long[] readTimestamps(Path csv, int frames) {
        if (!Files.isRegularFile(csv)) return null;
        List<String> lines;
        try {
            lines = Files.readAllLines(csv);
        } catch (IOException e) {
            throw new BadInputException(csv, "cannot read: " + e.getMessage(), e);
        }
        if (lines.size() - 1 != frames)
            throw new BadInputException(csv, "lists " + (lines.size() - 1) + " frames but the folder holds " + frames + " frames");
        long[] t = new long[frames];
        for (int i = 0; i < frames; i++) {
            String[] f = lines.get(i + 1).split(",");
            try {
                t[i] = Math.round(Double.parseDouble(f[1].trim()) * 1e9);
            } catch (RuntimeException e) {
                throw new BadInputException(csv, i + 2, "expected frame,time_s but found \"" + lines.get(i + 1) + "\"");
            }
            if (i > 0 && t[i] < t[i - 1]) throw new BadInputException(csv, i + 2, "time goes backwards");
        }
        return t;
    }

    public int frameCount() { return files.size(); }

    @Override public Frame next() {
        if (next >= files.size()) return null;
        int i = next++;
        // paced, a late reader gets the newest frame that is due, not a queue of stale ones (Pacer)
        while (paced && i + 1 < stamps.length && pacer.isDue(clockOffset + stamps[i + 1])) i = next++;
        long stamp = stamps[i];
        if (paced) pacer.waitUntil(clockOffset + stamp);
        Path file = files.get(i);
        Mat image = Imgcodecs.imread(file.toString(), Imgcodecs.IMREAD_UNCHANGED);
        if (image.empty()) throw new BadInputException(file, "not a PNG or JPEG image OpenCV can read");
        return new Frame(image, i, stamp);
    }

    @Override public double fps() { return fps; }

    @Override public String description() { return "replay " + folder; }

    @Override public void close() {}
}
