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

    /**
     * Told after each frame which face owns the view (its last box; null when nobody does), so a detector that follows
     * a few faces keeps following the owner however small they are among larger faces. The default ignores it.
     */
    default void owner(Box owner) {}

    @Override default void close() {}
}
