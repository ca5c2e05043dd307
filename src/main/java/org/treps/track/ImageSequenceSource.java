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
 * A folder of frames (0000.png, 0001.png, ... in name order), as written by {@code treps record}.
 * Timestamps are index / fps. When paced, next() waits so frames arrive at fps in real time, as from a camera;
 * unpaced, frames come as fast as they decode (tests, CSV runs).
 */
public final class ImageSequenceSource implements FrameSource, FrameRate {
    private final Path folder;
    private final List<Path> files;
    private final double fps;
    private final boolean paced;
    private final Pacer pacer = new Pacer();
    private int next;

    /** @throws BadInputException when the folder is missing or holds no PNG frames */
    public ImageSequenceSource(Path folder, double fps, boolean paced) {
        OpenCv.load();
        if (!(fps > 0 && fps <= 1000)) throw new BadInputException("replay frame rate " + fps + " is out of range (more than 0, at most 1000)");
        if (!Files.isDirectory(folder)) throw new BadInputException(folder, "no such frame folder");
        try (Stream<Path> list = Files.list(folder)) {
            files = list.filter(p -> p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")).sorted().toList();
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list frame folder: " + e.getMessage(), e);
        }
        if (files.isEmpty()) throw new BadInputException(folder, "frame folder holds no .png frames");
        this.folder = folder;
        this.fps = fps;
        this.paced = paced;
    }

    public int frameCount() { return files.size(); }

    @Override public Frame next() {
        if (next >= files.size()) return null;
        int i = next++;
        long stamp = Math.round(i * 1e9 / fps);
        if (paced) pacer.waitUntil(stamp);
        Path file = files.get(i);
        Mat image = Imgcodecs.imread(file.toString(), Imgcodecs.IMREAD_UNCHANGED);
        if (image.empty()) throw new BadInputException(file, "not a PNG image OpenCV can read");
        return new Frame(image, i, stamp);
    }

    @Override public double fps() { return fps; }

    @Override public String description() { return "replay " + folder; }

    @Override public void close() {}
}
