package org.treps.track;

import org.opencv.core.Mat;

/**
 * One captured frame. The image is 8-bit BGR or grey, in camera orientation (not mirrored).
 * The frame owns its Mat; whoever receives a frame from {@link FrameSource#next()} releases it when done.
 *
 * @param index           0 for the first frame of the source
 * @param timestampNanos  capture time on the source's clock: since opening for cameras, index/fps or recorded times for replays
 */
public record Frame(Mat image, int index, long timestampNanos) implements AutoCloseable {
    public int width() { return image.cols(); }
    public int height() { return image.rows(); }
    public double seconds() { return timestampNanos / 1e9; }

    @Override public void close() { image.release(); }
}
