package org.treps.capture;

import org.treps.model.NormalMap;

/**
 * What a photometric fit gives, all the photos' size: unit normals (camera frame, +y up), albedo per colour
 * channel in linear light (row-major RGB; may exceed 1 where a light was brighter than assumed), and a
 * confidence per pixel in 0..1 (docs/capture.md, "Confidence"): 0 where fewer than 3 observations were usable
 * and nothing was fitted, about 1 where many well-spread lights agree with a matte surface.
 */
public record CaptureMaps(NormalMap normals, float[] albedo, float[] confidence) {
    public CaptureMaps {
        int n = normals.width() * normals.height();
        if (albedo.length != 3 * n || confidence.length != n)
            throw new IllegalArgumentException("albedo " + albedo.length + " and confidence " + confidence.length + " do not match " + normals);
    }

    public int width() { return normals.width(); }
    public int height() { return normals.height(); }
}
