package org.treps.model;

/** A point on a stroke's path in canvas pixels, with the brush pressure there (0..1). */
public record ControlPoint(double x, double y, double pressure) {
    public ControlPoint {
        if (!Double.isFinite(x) || !Double.isFinite(y))
            throw new IllegalArgumentException("control point " + x + "," + y + " is not finite");
        if (!(pressure >= 0 && pressure <= 1))
            throw new IllegalArgumentException("pressure must lie in 0..1, was " + pressure);
    }
}
