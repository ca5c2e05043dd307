package org.treps.track;

import org.treps.model.CameraSettings;

/**
 * Where the tracked eye is relative to the screen, for a head-coupled view that makes the screen a true window
 * (Kooima, "Generalized Perspective Projection", 2008). Pure math.
 * <p>
 * <b>Screen frame</b> (metres): origin at the screen centre, x to the right as the visitor sees the screen, y up,
 * z out of the screen towards the visitor. The camera's lens sits at the settings' camera offset and looks straight
 * out of the screen (its axis along +z).
 * <p>
 * <b>Window coordinates</b> (what {@code org.treps.render.OffAxisFrustum} and the relief's parallax take): x, y from
 * the window's top-left corner in window widths, y down, z the eye's distance in front of the window plane in window
 * widths. Following Kooima, the window is given by three corners, lower-left {@code pa}, lower-right {@code pb} and
 * upper-left {@code pc}; the eye's coordinates are its projections on the window's right, up and normal unit vectors
 * {@code vr, vu, vn} measured from {@code pa}.
 */
public final class WindowEye {
    private WindowEye() {}

    /** A point or direction in the screen frame, metres. */
    public record Vec(double x, double y, double z) {
        public static final Vec ZERO = new Vec(0, 0, 0);
        public Vec plus(Vec o) { return new Vec(x + o.x, y + o.y, z + o.z); }
        public Vec minus(Vec o) { return new Vec(x - o.x, y - o.y, z - o.z); }
        public Vec times(double k) { return new Vec(x * k, y * k, z * k); }
        public double dot(Vec o) { return x * o.x + y * o.y + z * o.z; }
        public Vec cross(Vec o) { return new Vec(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x); }
        public double length() { return Math.sqrt(dot(this)); }
        public double distance(Vec o) { return minus(o).length(); }
        public Vec unit() { double l = length(); return new Vec(x / l, y / l, z / l); }
    }

    /** The eye in window coordinates (see the class comment). */
    public record Point(double x, double y, double z) {}

    /**
     * The eye in the screen frame, from its pixel position in the frame the detector saw, its depth from the camera
     * and the settings' field of view and camera offset. A pinhole camera: a pixel {@code du} right of the frame's
     * centre at depth {@code z} is {@code du * z / f} metres to the camera's right, and the camera's right is the
     * visitor's left unless the frame is mirrored.
     */
    public static Vec eyeInScreen(PixelPoint eye, double depthM, int frameWidth, int frameHeight, boolean mirrored, CameraSettings s) {
        // a turned camera (yaw, pitch) is the same pinhole; at yaw = pitch = 0 this is (cx - du z/f, cy - dv z/f, cz + z)
        PinholeCamera camera = new PinholeCamera(org.treps.model.RigCamera.of(s).pose(), s.fovDegrees(), frameWidth, frameHeight);
        return camera.atDepth(camera.ray(eye, mirrored), depthM);
    }

    /** The eye {@code pe} relative to the window with corners {@code pa} (lower-left), {@code pb} (lower-right), {@code pc} (upper-left). */
    public static Point inWindow(Vec pe, Vec pa, Vec pb, Vec pc) {
        Vec right = pb.minus(pa), up = pc.minus(pa);
        double width = right.length(), height = up.length();
        Vec vr = right.unit(), vu = up.unit(), vn = vr.cross(vu).unit();
        Vec fromA = pe.minus(pa);
        return new Point(vr.dot(fromA) / width, (height - vu.dot(fromA)) / width, vn.dot(fromA) / width);
    }

    /** The corners of a window {@code width} by {@code height} metres centred on the screen centre, in the screen plane. */
    public static Vec[] centredWindow(double width, double height) {
        return new Vec[] {new Vec(-width / 2, -height / 2, 0), new Vec(width / 2, -height / 2, 0), new Vec(-width / 2, height / 2, 0)};
    }

    /**
     * The tracked eye in the coordinates of a full-screen window {@code aspect} (height / width) times as high as the
     * settings' screen width; null before the first face (no distance yet).
     */
    public static Point of(TrackingEvent e, CameraSettings s, double aspect) {
        if (Double.isNaN(e.distanceM()) || e.frameWidth() == 0) return null;
        Vec pe = eyeInScreen(e.eye(), e.distanceM(), e.frameWidth(), e.frameHeight(), e.mirrored(), s);
        Vec[] c = centredWindow(s.screenWidthM(), s.screenWidthM() * aspect);
        return inWindow(pe, c[0], c[1], c[2]);
    }
}
