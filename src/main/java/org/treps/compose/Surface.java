package org.treps.compose;

import java.util.Objects;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.YAxis;

/**
 * The result of a build: the height field, its normal map (+y up, whatever {@code yAxis} says),
 * the Y convention exports should use by default, the time each step took, and the colour image
 * composited from the strokes when the build asked for one ({@link BuildOptions#colour()}; else null).
 */
public record Surface(HeightMap heightMap, NormalMap normalMap, YAxis yAxis, Timings timings, RgbaImage colour) {
    public Surface(HeightMap heightMap, NormalMap normalMap, YAxis yAxis, Timings timings) {
        this(heightMap, normalMap, yAxis, timings, null);
    }

    public Surface {
        Objects.requireNonNull(heightMap, "heightMap");
        Objects.requireNonNull(normalMap, "normalMap");
        Objects.requireNonNull(yAxis, "yAxis");
        Objects.requireNonNull(timings, "timings");
        if (!normalMap.sameSize(heightMap.width(), heightMap.height()))
            throw new IllegalArgumentException("normal map " + normalMap + " and height map " + heightMap + " differ in size");
        if (colour != null && (colour.width() != heightMap.width() || colour.height() != heightMap.height()))
            throw new IllegalArgumentException("colour image " + colour + " and height map " + heightMap + " differ in size");
    }

    public int width() { return heightMap.width(); }
    public int height() { return heightMap.height(); }
}
