package org.treps.track;

/** Where {@code treps record} puts frames: a PNG sequence folder ({@link FrameRecorder}) or an MJPEG .avi ({@link AviRecorder}). */
public interface Recorder extends AutoCloseable {
    /** Writes one frame; the frame is not modified. */
    void write(Frame frame);

    int frameCount();

    /** The mean frame rate of the recording so far, given the last frame's timestamp. */
    double fps(long lastNanos);

    @Override void close();
}
