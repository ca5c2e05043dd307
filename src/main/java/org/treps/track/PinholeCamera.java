package org.treps.track;

import org.treps.model.CameraPose;
import org.treps.track.WindowEye.Vec;

/**
 * A camera of known pose and field of view as a pinhole, in the screen frame ({@link WindowEye}): pixels to rays and
 * points back to pixels. Pure math, immutable.
 * <p>
 * At yaw = pitch = 0 the camera looks out of the screen (+z) with its image right along the screen's -x (it faces the
 * visitor, whose right is the screen's +x) and its image down along -y. Yaw turns the axis about the vertical towards
 * +x, pitch tips it up; image right stays horizontal (a camera is mounted level, not rolled).
 */
public final class PinholeCamera {
    private final CameraPose pose;
    private final Vec origin, forward, right, down;
    private final double focal;
    private final int width, height;

    public PinholeCamera(CameraPose pose, double fovDegrees, int width, int height) {
        this.pose = pose;
        this.width = width;
        this.height = height;
        double yaw = Math.toRadians(pose.yawDegrees()), pitch = Math.toRadians(pose.pitchDegrees());
        origin = new Vec(pose.xM(), pose.yM(), pose.zM());
        forward = new Vec(Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch));
        right = forward.cross(new Vec(0, 1, 0)).unit();
        down = forward.cross(right);
        focal = DistanceEstimator.focalPixels(width, fovDegrees);
    }

    /** A ray from the lens: {@code direction} is a unit vector. */
    public record Ray(Vec origin, Vec direction) {
        /** The point {@code t} metres along the ray. */
        public Vec at(double t) { return origin.plus(direction.times(t)); }

        /** How far {@code p} is from the ray's line. */
        public double distance(Vec p) {
            Vec d = p.minus(origin);
            return d.minus(direction.times(d.dot(direction))).length();
        }

        /** The same ray moved by {@code v} (a visitor who moved on since the frame it was seen in). */
        public Ray shifted(Vec v) { return new Ray(origin.plus(v), direction); }
    }

    public CameraPose pose() { return pose; }

    public Vec origin() { return origin; }

    /** The unit axis the camera looks along. */
    public Vec forward() { return forward; }

    public double focalPixels() { return focal; }

    public int width() { return width; }

    public int height() { return height; }

    /**
     * The ray through pixel {@code p} of the frame the detector saw; a mirrored frame is flipped about its centre
     * column first.
     */
    public Ray ray(PixelPoint p, boolean mirrored) {
        double du = p.x() - width / 2.0, dv = p.y() - height / 2.0;
        if (mirrored) du = -du;
        return new Ray(origin, forward.plus(right.times(du / focal)).plus(down.times(dv / focal)).unit());
    }

    /** The point on {@code ray} (one of this camera's) whose depth along the camera's axis is {@code depthM}. */
    public Vec atDepth(Ray ray, double depthM) {
        return ray.at(depthM / ray.direction().dot(forward));
    }

    /** How far in front of the camera {@code p} is, along its axis (negative behind it). */
    public double depth(Vec p) { return p.minus(origin).dot(forward); }

    /** The pixel (unmirrored) where {@code p} is seen, or null when it is not in front of the camera. */
    public PixelPoint project(Vec p) {
        Vec d = p.minus(origin);
        double z = d.dot(forward);
        if (!(z > 0)) return null;
        return new PixelPoint(width / 2.0 + focal * d.dot(right) / z, height / 2.0 + focal * d.dot(down) / z);
    }
}
