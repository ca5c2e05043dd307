package org.treps.filters;

import org.treps.model.HeightMap;

/** Runs on the whole height field after the strokes are composed (or on a plain image's grayscale). */
public interface TextureFilter extends Filter {
    /** @param src not modified. @return a new map of the same size */
    HeightMap apply(HeightMap src);
}
