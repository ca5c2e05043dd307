package org.treps.render.viewer;

/**
 * How a {@link ViewerOffset} changes the view. The seed tilted the canvas by up to {@code maxAngleDegrees}
 * around y (for x) and x (for y); {@code offAxis} instead keeps the canvas still and moves the eye, with an
 * asymmetric frustum through the window edges, so the screen looks like a window onto the canvas.
 */
public record HeadCoupling(double maxAngleDegrees, boolean offAxis) {
    public static final HeadCoupling DEFAULT = new HeadCoupling(15, false);

    public HeadCoupling {
        if (!(maxAngleDegrees >= 0 && maxAngleDegrees <= 90))
            throw new IllegalArgumentException("the largest tilt must lie in 0..90 degrees, was " + maxAngleDegrees);
    }
}
