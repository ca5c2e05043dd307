package org.treps.render;

import org.treps.compose.relief.HorizonBaker;
import org.treps.compose.relief.HorizonMap;
import org.treps.model.HeightMap;

/**
 * The height field as the renderers take it: the heights, the depth a height of 1 stands (pixels of the colour
 * image, the chain's NormalMap strength by default) and the horizon map baked once for that depth, from which the
 * shaders read shadows and ambient occlusion for any light position.
 */
public record ReliefMaps(HeightMap heights, HorizonMap horizons) {
    public ReliefMaps {
        if (!heights.sameSize(horizons.width(), horizons.height()))
            throw new IllegalArgumentException("heights " + heights + " and horizons " + horizons.width() + "x" + horizons.height() + " differ in size");
    }

    /** Bakes the horizons of {@code heights} (not modified) for {@code depthPx}. */
    public static ReliefMaps bake(HeightMap heights, double depthPx) {
        return new ReliefMaps(heights, HorizonBaker.bake(heights, depthPx));
    }

    /** How many pixels a height of 1 stands. */
    public double depth() { return horizons.depth(); }

    /** The depth in canvas widths, the unit of the shading space. */
    public double depthInCanvasWidths() { return horizons.depth() / heights.width(); }

    /**
     * The normal texture with the height in its alpha channel (RGBA bytes, rows top first): the parallax march and
     * the raised surface point read it in the same fetch as the normal.
     */
    public byte[] normalsWithHeight(org.treps.model.NormalMap normals) {
        byte[] rgb = NormalTexture.encode(normals, 1.0);
        float[] h = heights.data();
        byte[] rgba = new byte[h.length * 4];
        for (int i = 0; i < h.length; i++) {
            rgba[4 * i] = rgb[3 * i];
            rgba[4 * i + 1] = rgb[3 * i + 1];
            rgba[4 * i + 2] = rgb[3 * i + 2];
            rgba[4 * i + 3] = heightByte(h[i]);
        }
        return rgba;
    }

    /** A height as the normal texture's alpha carries it ({@link #normalsWithHeight}): 0..1 to 0..255. */
    public static byte heightByte(float h) {
        return (byte) Math.round(Math.max(0, Math.min(1, h)) * 255);
    }

    /**
     * Both maps averaged over {@code f x f} blocks for a GL whose textures cannot hold them whole; the depth shrinks
     * with the pixels, so the relief keeps its size in canvas widths.
     */
    public ReliefMaps shrink(int f) {
        if (f == 1) return this;
        HeightMap h = TextureFit.shrink(heights, f);
        int w = horizons.width(), ht = horizons.height();
        int[] low = TextureFit.shrink(new org.treps.model.RgbaImage(w, ht, horizons.lowAzimuths()), f).pixels();
        int[] high = TextureFit.shrink(new org.treps.model.RgbaImage(w, ht, horizons.highAzimuths()), f).pixels();
        float[] ao = TextureFit.shrink(horizons.ambientOcclusion(), f).data();
        return new ReliefMaps(h, new HorizonMap(h.width(), h.height(), depth() / f, low, high, ao));
    }
}
