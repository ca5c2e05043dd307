package org.treps.track;

/**
 * What the tracker made of one frame. Immutable; published from the tracker thread to listeners.
 * Pixel coordinates are in the frame the detector saw: mirrored when {@link #mirrored()} is true.
 *
 * @param frameIndex      index of the frame in its source
 * @param timestampNanos  the frame's capture time on its source's clock
 * @param detected        whether a face was accepted in this frame
 * @param state           what the smoothed point is doing (tracking, holding, easing back, ...)
 * @param face            the accepted face box, or null when none
 * @param rawEye          the eye point measured in this frame, or null when none
 * @param eye             the smoothed eye point (never null: it holds or rests at the centre without a face)
 * @param viewerX         -1..1: the viewer's offset from the calibrated centre towards the right of the screen
 * @param viewerY         -1..1: the viewer's offset from the calibrated centre upwards
 * @param yawDegrees      how far the canvas turns about its vertical axis: viewerX times the painting rotation x
 * @param pitchDegrees    how far it turns about its horizontal axis: viewerY times the painting rotation y
 * @param confidence      0..1, the detector's confidence in the face; 0 without one
 * @param detectionMillis time spent preparing the frame and detecting faces
 * @param distanceM       the eyes' depth from the camera in metres, smoothed and held like the eye point
 *                        ({@link DistanceEstimator}); NaN before the first face
 */
public record TrackingEvent(int frameIndex, long timestampNanos, boolean detected, TrackState state, Box face,
                            PixelPoint rawEye, PixelPoint eye, double viewerX, double viewerY, double yawDegrees,
                            double pitchDegrees, double confidence, double detectionMillis, int frameWidth,
                            int frameHeight, boolean mirrored, double distanceM) implements HeadEvent {

    /** The event before any frame: the viewer at the centre. */
    public static TrackingEvent idle() {
        return new TrackingEvent(-1, 0, false, TrackState.CENTRED, null, null, new PixelPoint(0, 0), 0, 0, 0, 0, 0, 0, 0, 0, false, Double.NaN);
    }

    public double seconds() { return timestampNanos / 1e9; }
}
