package org.treps.track;

/**
 * One face a detector reports.
 *
 * @param confidence     0..1: BlazeFace's score; for cascades a saturating count of the neighbouring windows that agreed
 * @param imageLeftEye   the pupil nearer the left edge of the frame as given to the detector, or null when it finds no eyes
 * @param imageRightEye  the pupil nearer the right edge, or null
 */
public record FaceCandidate(Box box, double confidence, PixelPoint imageLeftEye, PixelPoint imageRightEye) {
    public boolean hasEyes() { return imageLeftEye != null && imageRightEye != null; }
}
