package org.treps.model;

import java.util.Objects;
import org.treps.model.CameraSettings.WindowSize;

/**
 * One camera of several: which device (V4L2 index; a replay stands in for it on the command line), its own
 * calibration (horizontal field of view, capture size) and its pose relative to the screen. Immutable.
 */
public record RigCamera(int index, double fovDegrees, WindowSize windowSize, CameraPose pose) {
    public RigCamera {
        Objects.requireNonNull(windowSize);
        Objects.requireNonNull(pose);
        if (index < 0) throw new BadInputException("camera index " + index + " is negative");
        CameraSettings.FOV_DEGREES.check(fovDegrees);
    }

    /** The first camera as today's single-camera settings describe it (index, field of view, size, position, yaw, pitch). */
    public static RigCamera of(CameraSettings s) {
        return new RigCamera(s.cameraIndex(), s.fovDegrees(), s.windowSize(),
                new CameraPose(s.cameraXM(), s.cameraYM(), s.cameraZM(), s.cameraYawDegrees(), s.cameraPitchDegrees()));
    }

    /** {@code s} with this camera's index, calibration and pose in place of the first camera's (what one camera's tracker reads). */
    public CameraSettings applyTo(CameraSettings s) {
        return s.withCameraIndex(index).withWindowSize(windowSize).with(CameraSettings.FOV_DEGREES, fovDegrees)
                .with(CameraSettings.CAMERA_X_M, pose.xM()).with(CameraSettings.CAMERA_Y_M, pose.yM())
                .with(CameraSettings.CAMERA_Z_M, pose.zM()).with(CameraSettings.CAMERA_YAW_DEGREES, pose.yawDegrees())
                .with(CameraSettings.CAMERA_PITCH_DEGREES, pose.pitchDegrees());
    }
}
