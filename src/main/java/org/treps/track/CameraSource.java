package org.treps.track;

import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.treps.model.CameraSettings.WindowSize;

/** A live camera through OpenCV's VideoCapture (V4L2 on Linux). Timestamps are capture times since the camera opened. */
public final class CameraSource implements FrameSource {
    /** Empty reads in a row before the camera counts as unplugged; a V4L2 camera drops a frame now and then. */
    private static final int MAX_FAILED_READS = 15;
    /** ...or this long without a frame: an unplugged V4L2 device can block each read for seconds. */
    private static final long MAX_SILENCE_NANOS = 2_000_000_000L;
    private final int index;
    private final VideoCapture capture;
    private final long openedNanos = System.nanoTime();
    private int frames;

    /**
     * Opens camera {@code index} and asks for {@code size}; the camera may deliver another size.
     *
     * @throws CameraUnavailableException when no camera answers at that index
     */
    public CameraSource(int index, WindowSize size) {
        OpenCv.load();
        this.index = index;
        // V4L2 directly on Linux: CAP_ANY also probes the Orbbec depth-camera backend, which logs an error of its own
        boolean linux = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).contains("linux");
        this.capture = new VideoCapture(index, linux ? Videoio.CAP_V4L2 : Videoio.CAP_ANY);
        if (!capture.isOpened()) {
            capture.release();
            throw CameraUnavailableException.notFound(index);
        }
        capture.set(Videoio.CAP_PROP_FRAME_WIDTH, size.width);
        capture.set(Videoio.CAP_PROP_FRAME_HEIGHT, size.height);
    }

    @Override public Frame next() {
        Mat image = new Mat();
        long start = System.nanoTime();
        for (int failures = 0; failures < MAX_FAILED_READS && System.nanoTime() - start < MAX_SILENCE_NANOS; failures++) {
            if (capture.read(image) && !image.empty()) return new Frame(image, frames++, System.nanoTime() - openedNanos);
        }
        image.release();
        throw CameraUnavailableException.stopped(index);
    }

    @Override public String description() { return "camera " + index; }

    @Override public void close() { capture.release(); }
}
