package org.treps.render;

/**
 * The view through a window from an eye that need not sit on the window's axis: an asymmetric (off-axis) frustum
 * whose edges pass through the window's edges, so the window plane stays fixed in the frame wherever the eye is
 * (Kooima's generalised perspective projection for a window facing the eye's z axis). Pure math, no GL.
 * <p>
 * Window coordinates: the window is 1 wide and {@code aspect} high; the eye is given from the window's
 * <b>top-left</b> corner, x right and y <b>down</b> in window widths, z its distance in front of the window in
 * window widths — the same units as a light on the canvas (x, y·aspect, z). The resulting eye space is GL's:
 * origin at the eye, x right, y up, looking down −z, with the window plane at z = −eyeZ.
 *
 * @param left,right,bottom,top the frustum at the near plane, as glFrustum takes them
 * @param eyeX,eyeY,eyeZ        the eye relative to the window centre, x right, y <b>up</b>, z out (window widths):
 *                              the translation from the window's frame to the eye's
 */
public record OffAxisFrustum(double left, double right, double bottom, double top, double near, double far,
                             double eyeX, double eyeY, double eyeZ) {
    public OffAxisFrustum {
        if (!(near > 0 && far > near)) throw new IllegalArgumentException("need 0 < near < far, got " + near + ", " + far);
        if (!(right > left && top > bottom)) throw new IllegalArgumentException("empty frustum");
    }

    /**
     * The frustum through a window {@code aspect} high (1 wide) from the eye at {@code x, y} (from the top-left, y down)
     * and distance {@code z}, all in window widths; {@code near} and {@code far} are distances from the eye.
     */
    public static OffAxisFrustum through(double aspect, double x, double y, double z, double near, double far) {
        if (!(aspect > 0)) throw new IllegalArgumentException("aspect must be positive, was " + aspect);
        if (!(z > 0 && Double.isFinite(z))) throw new IllegalArgumentException("the eye must be in front of the window (z > 0), was " + z);
        if (!(Double.isFinite(x) && Double.isFinite(y))) throw new IllegalArgumentException("eye position must be finite");
        double ex = x - 0.5, ey = aspect / 2 - y;   // from the centre, y up
        double s = near / z;                        // similar triangles: window edge at distance z -> near plane
        return new OffAxisFrustum((-0.5 - ex) * s, (0.5 - ex) * s, (-aspect / 2 - ey) * s, (aspect / 2 - ey) * s,
                near, far, ex, ey, z);
    }

    /** The same projection for a scene measured in units {@code unit} times larger (e.g. Java 3D's 2-unit-wide window). */
    public OffAxisFrustum scaled(double unit) {
        if (!(unit > 0)) throw new IllegalArgumentException("unit must be positive, was " + unit);
        return new OffAxisFrustum(left * unit, right * unit, bottom * unit, top * unit, near * unit, far * unit,
                eyeX * unit, eyeY * unit, eyeZ * unit);
    }

    /** The glFrustum matrix, column-major (as glLoadMatrix and Java 3D's Transform3D(double[]) transposed take it). */
    public double[] matrix() {
        double w = right - left, h = top - bottom, d = far - near;
        return new double[] {
                2 * near / w, 0, 0, 0,
                0, 2 * near / h, 0, 0,
                (right + left) / w, (top + bottom) / h, -(far + near) / d, -1,
                0, 0, -2 * far * near / d, 0};
    }

    /**
     * Normalised device coordinates (x, y, z in −1..1 inside the frustum) of a point given in the window's frame
     * (origin at the window centre, x right, y up, z out of the window, window widths): what the frame shows where.
     */
    public double[] project(double px, double py, double pz) {
        double x = px - eyeX, y = py - eyeY, z = pz - eyeZ;   // into eye space
        double[] m = matrix();
        double cx = m[0] * x + m[8] * z, cy = m[5] * y + m[9] * z, cz = m[10] * z + m[14], cw = -z;
        return new double[] {cx / cw, cy / cw, cz / cw};
    }
}
