package org.treps.render.reference;

import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.TextureFit;

/**
 * The lit frames of a live view (the GUI's Lit preview while a build runs): the CPU Phong of a partial
 * surface, lit at most {@code maxSide} pixels long so that a frame costs tens of milliseconds rather than
 * the half second a 1024x768 canvas takes. The caller scales it up for show. Thread-confined.
 */
public final class LivePreview {
    private final RgbaImage smallColour;
    private final int factor;

    public LivePreview(RgbaImage colour, int maxSide) {
        factor = TextureFit.factor(colour.width(), colour.height(), maxSide);
        smallColour = TextureFit.shrink(colour, factor);
    }

    /** {@code normals} (the colour image's size) lit from the top left, shrunk. */
    public RgbaImage light(NormalMap normals) {
        return ReferenceRenderer.render(smallColour, TextureFit.shrink(normals, factor), Shading.PHONG, Lighting.defaults());
    }
}
