package org.treps.filters;

import org.treps.model.HeightMap;

/**
 * A filter defined by one operation on a float plane: on a stroke it maps the working value, on the
 * height field it maps the heights.
 */
public interface PlaneFilter extends StrokeFilter, TextureFilter {
    /** @param src w*h values, not modified. @return a new array of w*h values */
    float[] applyToPlane(float[] src, int w, int h);

    @Override default StrokeField apply(StrokeField src) {
        return src.withValue(applyToPlane(src.value(), src.width(), src.height()));
    }

    @Override default HeightMap apply(HeightMap src) {
        return new HeightMap(src.width(), src.height(), applyToPlane(src.data(), src.width(), src.height()));
    }
}
