package org.treps.track;

/** A point in frame pixels, x right, y down. */
public record PixelPoint(double x, double y) {
    public double distance(PixelPoint o) { return Math.hypot(x - o.x, y - o.y); }

    public PixelPoint mirrored(int frameWidth) { return new PixelPoint(frameWidth - x, y); }

    /** The point {@code t} of the way from this one to {@code o}. */
    public PixelPoint towards(PixelPoint o, double t) { return new PixelPoint(x + (o.x - x) * t, y + (o.y - y) * t); }
}
