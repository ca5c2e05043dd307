package org.treps.model;

import java.util.List;

/** A stroke that also keeps its path, colour and brush size: enough to paint it again. */
public final class SmoothStroke extends Stroke {
    private final int colourRgb;
    private final double brushSize;
    private final List<ControlPoint> points;

    public SmoothStroke(Placement placement, StrokeImageSource images, int colourRgb, double brushSize, List<ControlPoint> points) {
        super(placement, images);
        if (points.isEmpty()) throw new IllegalArgumentException("stroke " + placement.id() + ": a smooth stroke needs at least one point");
        if (!(brushSize >= 0) || !Double.isFinite(brushSize))
            throw new IllegalArgumentException("stroke " + placement.id() + ": brush size must be a finite non-negative number, was " + brushSize);
        this.colourRgb = colourRgb & 0xFFFFFF;
        this.brushSize = brushSize;
        this.points = List.copyOf(points);
    }

    /** Paint colour 0xRRGGBB. */
    public int colourRgb() { return colourRgb; }
    /** Brush diameter in canvas pixels. */
    public double brushSize() { return brushSize; }
    public List<ControlPoint> points() { return points; }

    @Override public boolean equals(Object o) {
        return super.equals(o) && o instanceof SmoothStroke s
                && s.colourRgb == colourRgb && Double.compare(s.brushSize, brushSize) == 0 && s.points.equals(points);
    }

    @Override public int hashCode() { return 31 * super.hashCode() + points.hashCode(); }

    @Override public String toString() {
        return "SmoothStroke" + placement() + String.format("[#%06X size=%s points=%d]", colourRgb, brushSize, points.size());
    }
}
