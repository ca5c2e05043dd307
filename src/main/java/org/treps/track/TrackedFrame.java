package org.treps.track;

import org.treps.model.RgbaImage;

/**
 * The last processed frame for display in the calibration dialog: the image as the detector saw it (mirrored if
 * mirroring is on), the event computed from it, and the eye window (green in the dialog; the face box is red).
 *
 * @param eyeWindow null when no face was found
 */
public record TrackedFrame(RgbaImage image, TrackingEvent event, Box eyeWindow) {
}
