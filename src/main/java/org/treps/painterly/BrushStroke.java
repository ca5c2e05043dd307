package org.treps.painterly;

import java.util.List;
import org.treps.model.ControlPoint;

/**
 * One planned stroke: its path, brush radius, colour and opacity, and the seed of its bristle texture.
 * Everything needed to render it again, so the atlas pass re-renders instead of keeping images in memory.
 *
 * @param layer   brush layer index, 0 for the largest brush
 * @param radius  brush radius in canvas pixels (the file stores the diameter)
 * @param colourRgb paint colour 0xRRGGBB
 * @param points  the path in canvas pixels, with pressure; coordinates rounded as the stroke file stores them
 */
record BrushStroke(int layer, double radius, int colourRgb, double opacity, List<ControlPoint> points, long textureSeed) {
    BrushStroke {
        points = List.copyOf(points);
        if (points.isEmpty()) throw new IllegalArgumentException("a stroke needs at least one point");
        if (!(radius > 0)) throw new IllegalArgumentException("brush radius must be positive, was " + radius);
    }

    /** Rounds to hundredths, the precision written to the stroke file, so a re-read stroke renders the same. */
    static double hundredths(double v) {
        return Math.round(v * 100) / 100.0;
    }
}
