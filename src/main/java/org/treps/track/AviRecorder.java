package org.treps.track;

import java.nio.file.Path;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoWriter;
import org.opencv.videoio.Videoio;
import org.treps.model.BadInputException;

/**
 * Saves frames as an MJPEG .avi through OpenCV's own AVI writer (fourcc MJPG; no FFmpeg needed), which
 * {@link VideoFileSource} reads back. An AVI has one frame rate for the whole file, given up front, so uneven
 * camera timing is not kept (a PNG sequence keeps it in timestamps.csv). The writer opens on the first frame,
 * whose size fixes the video's.
 */
public final class AviRecorder implements Recorder {
    private final Path file;
    /** What OpenCV writes: {@code file} itself when it ends in .avi, else a sibling that does. */
    private final Path written;
    private final double fps;
    private final int quality;
    private VideoWriter writer;
    private int width, height;
    private long firstNanos = -1;
    private int count;

    /**
     * @param file    where to write; OpenCV's writer insists on an .avi name, so for any other name (an atomic
     *                write's temp file) it writes {@code file.avi} and renames that to {@code file} on close
     * @param fps     the frame rate written into the file
     * @param quality JPEG quality 1..100
     */
    public AviRecorder(Path file, double fps, int quality) {
        if (!(fps > 0 && fps <= 1000)) throw new BadInputException("video frame rate " + fps + " is out of range (more than 0, at most 1000)");
        if (quality < 1 || quality > 100) throw new BadInputException("JPEG quality " + quality + " is out of range (1..100)");
        OpenCv.load();
        this.file = file;
        boolean avi = file.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith(".avi");
        this.written = avi ? file : file.resolveSibling(file.getFileName() + ".avi");
        this.fps = fps;
        this.quality = quality;
    }

    @Override public void write(Frame frame) {
        if (writer == null) open(frame);
        if (frame.width() != width || frame.height() != height)
            throw new BadInputException(file, "frame " + frame.index() + " is " + frame.width() + "x" + frame.height()
                    + " but the video is " + width + "x" + height);
        Mat image = frame.image();
        Mat converted = null;
        if (image.channels() == 1) {   // the MJPEG writer is opened for three channels; grey frames are spread to them
            converted = new Mat();
            Imgproc.cvtColor(image, converted, Imgproc.COLOR_GRAY2BGR);
            image = converted;
        }
        writer.write(image);
        if (converted != null) converted.release();
        if (firstNanos < 0) firstNanos = frame.timestampNanos();
        count++;
    }

    private void open(Frame first) {
        width = first.width();
        height = first.height();
        writer = new VideoWriter();
        org.opencv.core.MatOfInt params = new org.opencv.core.MatOfInt(Videoio.VIDEOWRITER_PROP_QUALITY, quality);
        boolean ok = writer.open(written.toString(), Videoio.CAP_OPENCV_MJPEG, VideoWriter.fourcc('M', 'J', 'P', 'G'), fps,
                new Size(width, height), params);
        params.release();
        if (!ok || !writer.isOpened()) {
            writer.release();
            writer = null;
            throw new BadInputException(file, "cannot open an MJPEG .avi for writing here");
        }
    }

    @Override public int frameCount() { return count; }

    /** The rate the file plays at; the camera's own rate may differ (see the class comment). */
    @Override public double fps(long lastNanos) {
        return count < 2 ? fps : (count - 1) / ((lastNanos - firstNanos) / 1e9);
    }

    /** The frame rate written into the file. */
    public double nominalFps() { return fps; }

    @Override public void close() {
        if (writer == null) return;
        writer.release();
        writer = null;
        if (written.equals(file)) return;
        try {
            java.nio.file.Files.move(written, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        } catch (java.io.IOException e) {
            throw new BadInputException(file, "cannot finish the video: " + e.getMessage(), e);
        }
    }
}
