package org.treps.track;

/** Where frames come from: a camera, a recorded video or an image-sequence folder. Used by one thread at a time. */
public interface FrameSource extends AutoCloseable {
    /**
     * The next frame, waiting for it if the source is paced; null when a recording has ended.
     *
     * @throws CameraUnavailableException when a camera stops delivering frames (unplugged)
     */
    Frame next();

    /** What this source reads, for messages: "camera 0", "replay frames/". */
    String description();

    @Override void close();
}
