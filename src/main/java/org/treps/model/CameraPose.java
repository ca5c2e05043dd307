package org.treps.model;

/**
 * Where a camera sits and where it looks, in the screen frame: metres from the screen centre (x to the right as the
 * visitor sees the screen, y up, z out of the screen towards the visitor), turned by {@code yawDegrees} about the
 * vertical towards +x and tipped up by {@code pitchDegrees} from looking straight out along +z. Immutable; a pose
 * that looks away from the room (its axis within {@value #MIN_FACING_DEGREES} degrees of the screen plane, or behind
 * it) is refused, since such a camera could never see a visitor in front of the painting.
 */
public record CameraPose(double xM, double yM, double zM, double yawDegrees, double pitchDegrees) {
    /** The camera's axis must point at least this far out of the screen plane. */
    public static final double MIN_FACING_DEGREES = 10;

    public CameraPose {
        for (double v : new double[] {xM, yM, zM, yawDegrees, pitchDegrees})
            if (!Double.isFinite(v)) throw new BadInputException("camera pose " + describe(xM, yM, zM, yawDegrees, pitchDegrees) + " is not a number");
        if (facingZ(yawDegrees, pitchDegrees) < Math.sin(Math.toRadians(MIN_FACING_DEGREES)))
            throw new BadInputException("camera pose " + describe(xM, yM, zM, yawDegrees, pitchDegrees)
                    + " faces away from the room: its axis must point out of the screen (yaw and pitch well inside ±90°)");
    }

    /** Looking straight out of the screen from {@code (x, y, z)}. */
    public static CameraPose at(double x, double y, double z) { return new CameraPose(x, y, z, 0, 0); }

    /** The z component of the camera's unit axis: how directly it looks into the room. */
    public double facingZ() { return facingZ(yawDegrees, pitchDegrees); }

    /** Whether another pose is the same to within a millimetre and a tenth of a degree (two cameras cannot share one). */
    public boolean sameAs(CameraPose o) {
        return Math.abs(xM - o.xM) < 1e-3 && Math.abs(yM - o.yM) < 1e-3 && Math.abs(zM - o.zM) < 1e-3
                && Math.abs(yawDegrees - o.yawDegrees) < 0.1 && Math.abs(pitchDegrees - o.pitchDegrees) < 0.1;
    }

    @Override public String toString() { return describe(xM, yM, zM, yawDegrees, pitchDegrees); }

    private static double facingZ(double yaw, double pitch) {
        return Math.cos(Math.toRadians(yaw)) * Math.cos(Math.toRadians(pitch));
    }

    private static String describe(double x, double y, double z, double yaw, double pitch) {
        return String.format(java.util.Locale.ROOT, "(%.3f, %.3f, %.3f) m, yaw %.1f°, pitch %.1f°", x, y, z, yaw, pitch);
    }
}
