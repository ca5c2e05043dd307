package org.treps.track;

import org.treps.track.PinholeCamera.Ray;

/**
 * One face one camera saw in one frame, turned into the screen frame: the ray from that camera's lens through the
 * eye point, and how deep along the camera's axis the face's size puts it ({@link DistanceEstimator#measure}).
 *
 * @param camera     the camera's position in the rig, from 0
 * @param ray        from the lens through the eye point, screen frame
 * @param faceDepthM the face-size depth along the camera's axis (uncalibrated: a population-average face)
 * @param eye        the eye point in the frame the detector saw
 * @param face       the face box in that frame
 */
public record Sighting(int camera, PinholeCamera lens, Ray ray, double faceDepthM, PixelPoint eye, Box face) {
    /** The point the face's size alone puts on the ray, its depth scaled by {@code scale}. */
    public WindowEye.Vec atFaceDepth(double scale) { return lens.atDepth(ray, faceDepthM * scale); }
}
