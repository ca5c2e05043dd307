package org.treps.track;

import org.treps.model.CameraSettings;

/**
 * How far the visitor's eyes are from the camera, from how large the face looks: a pinhole camera of the settings'
 * horizontal field of view sees a length L at depth z as L * f / z pixels, f = (frame width / 2) / tan(fov / 2).
 * The length is the spacing of the pupils (63 mm, the adult mean) when the detector gives eye keypoints, else the
 * face box's width (taken as 15 cm). Both are population averages and the field of view is a nominal figure, so the
 * result may be off by a constant factor until calibrated (the settings' distance scale); it scales correctly
 * whatever the factor: half the face size is twice the distance. The result is the depth along the camera's axis.
 */
public final class DistanceEstimator {
    /** Mean adult interpupillary distance. */
    static final double EYE_SPACING_M = 0.063;
    /** A cascade box's width on a real face, roughly. */
    static final double FACE_BOX_M = 0.15;
    /** Time constant of the smoothing: long enough to still a one-pixel wobble of a small face, short enough to follow a walk. */
    static final double SMOOTHING_SECONDS = 0.12;

    private double smoothed = Double.NaN;
    private double lastSeconds;

    /** The focal length in pixels of a frame {@code width} wide. */
    public static double focalPixels(int width, double fovDegrees) {
        return width / 2.0 / Math.tan(Math.toRadians(fovDegrees) / 2);
    }

    /** The depth of the face in metres for one frame, calibrated by the settings' distance scale. */
    public static double measure(FaceCandidate face, int frameWidth, CameraSettings s) {
        double f = focalPixels(frameWidth, s.fovDegrees());
        double metres = face.hasEyes()
                ? f * EYE_SPACING_M / Math.max(1e-6, face.imageLeftEye().distance(face.imageRightEye()))
                : f * FACE_BOX_M / Math.max(1e-6, face.box().width());
        return metres * s.distanceScale();
    }

    /**
     * The smoothed distance: {@code measured} (NaN when no face this frame) low-passed over time; the last value is
     * held while the face is missing, and a face seen again after {@value FacePicker#OWNER_GONE_SECONDS} s starts afresh.
     * NaN until a first face.
     */
    public double update(double measured, double seconds) {
        if (Double.isNaN(measured)) return smoothed;
        double dt = seconds - lastSeconds;
        if (Double.isNaN(smoothed) || dt >= FacePicker.OWNER_GONE_SECONDS || dt < 0) smoothed = measured;
        else smoothed += (measured - smoothed) * (1 - Math.exp(-dt / SMOOTHING_SECONDS));
        lastSeconds = seconds;
        return smoothed;
    }
}
