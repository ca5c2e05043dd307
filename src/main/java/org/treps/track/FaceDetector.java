package org.treps.track;

import java.util.List;
import org.opencv.core.Mat;

/** Finds faces in one prepared frame. Not thread-safe: the tracker thread owns its detector. */
public interface FaceDetector extends AutoCloseable {
    /**
     * @param colour   the frame as 8-bit BGR, already mirrored if mirroring is on. Not modified.
     * @param prepared the same frame as 8-bit grey, equalised and thresholded. Not modified.
     * @return every face found, in no particular order; boxes in frame pixels
     */
    List<FaceCandidate> detect(Mat colour, Mat prepared);

    @Override default void close() {}
}
