package org.treps.track;

/** An axis-aligned rectangle in frame pixels (x, y = top-left corner). */
public record Box(double x, double y, double width, double height) {
    public double area() { return width * height; }
    public double centreX() { return x + width / 2; }
    public double centreY() { return y + height / 2; }

    /** This box shrunk (or grown) by {@code factor} about its centre. */
    public Box scaled(double factor) {
        double w = width * factor, h = height * factor;
        return new Box(centreX() - w / 2, centreY() - h / 2, w, h);
    }

    /** The point at fractions (fx, fy) of the box. */
    public PixelPoint at(double fx, double fy) {
        return new PixelPoint(x + fx * width, y + fy * height);
    }

    /** Intersection over union: 0 for disjoint boxes, 1 for the same box. */
    public double iou(Box o) {
        double ix = Math.min(x + width, o.x + o.width) - Math.max(x, o.x);
        double iy = Math.min(y + height, o.y + o.height) - Math.max(y, o.y);
        if (ix <= 0 || iy <= 0) return 0;
        return ix * iy / (area() + o.area() - ix * iy);
    }

    /** The same box seen in a frame of width {@code frameWidth} flipped left to right. */
    public Box mirrored(int frameWidth) {
        return new Box(frameWidth - x - width, y, width, height);
    }
}
