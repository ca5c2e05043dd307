package org.treps.painterly;

import org.treps.model.RgbaImage;

/** A rendered stroke: straight-alpha ARGB pixels (alpha = coverage) and where they sit on the canvas. */
record StrokeImage(int x, int y, int width, int height, int[] argb) {
    RgbaImage toRgba() {
        return new RgbaImage(width, height, argb.clone());
    }
}
