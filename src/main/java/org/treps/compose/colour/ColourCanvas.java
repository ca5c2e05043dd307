package org.treps.compose.colour;

import org.treps.model.RgbaImage;

/**
 * A colour image built up stroke by stroke, back to front. Not thread-safe: the compositor blends on
 * one thread, in paint order, so the result does not depend on the worker count.
 */
public interface ColourCanvas {
    /** White gesso, the default ground. */
    int WHITE = 0xFFFFFF;

    /**
     * Lays {@code stroke} (straight alpha = coverage) with its top-left corner at canvas pixel (x, y),
     * clipped at the canvas edges.
     */
    void paint(RgbaImage stroke, int x, int y);

    /** The canvas now, as an opaque image (a new one each call). */
    RgbaImage image();
}
