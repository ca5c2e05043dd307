package org.treps.model;

import java.util.Objects;
import java.util.function.Supplier;

/**
 * A surface measured rather than built: the normal and height maps of a photometric-stereo capture
 * (`treps capture --out-dir`), which every command lights, meshes and exports instead of building a height
 * from the colour image. The maps are read on first use, so `treps info` reads neither.
 */
public final class MeasuredSurface {
    private final Supplier<NormalMap> normals;
    private final Supplier<HeightMap> heights;
    private final double depthPixels;
    private final int photos;
    private final Double pixelMm;
    private volatile NormalMap normalCache;
    private volatile HeightMap heightCache;

    /**
     * @param depthPixels the relief's depth in pixels of the image: height 1 stands this far above height 0
     * @param pixelMm     the size of a pixel on the canvas, or null when the capture had no scale
     * @param photos      how many photos it was measured from
     */
    public MeasuredSurface(Supplier<NormalMap> normals, Supplier<HeightMap> heights, double depthPixels, Double pixelMm, int photos) {
        this.normals = Objects.requireNonNull(normals, "normals");
        this.heights = Objects.requireNonNull(heights, "heights");
        if (!(depthPixels >= 0 && Double.isFinite(depthPixels))) throw new IllegalArgumentException("depth " + depthPixels + " pixels");
        this.depthPixels = depthPixels;
        this.photos = photos;
        if (pixelMm != null && !(pixelMm > 0 && Double.isFinite(pixelMm))) throw new IllegalArgumentException("pixel " + pixelMm + " mm");
        this.pixelMm = pixelMm;
    }

    /** Unit normals, +y up. */
    public NormalMap normals() {
        NormalMap n = normalCache;
        if (n == null) synchronized (this) { if ((n = normalCache) == null) normalCache = n = normals.get(); }
        return n;
    }

    /** Heights 0..1 over the relief depth. */
    public HeightMap heights() {
        HeightMap h = heightCache;
        if (h == null) synchronized (this) { if ((h = heightCache) == null) heightCache = h = heights.get(); }
        return h;
    }

    /** Millimetres from height 0 to height 1, or null when unknown. */
    public Double depthMm() { return pixelMm == null ? null : depthPixels * pixelMm; }

    /** Pixels of the image from height 0 to height 1: what the renderers' shadows and parallax need. */
    public double depthPixels() { return depthPixels; }

    public int photos() { return photos; }

    /** Millimetres a pixel on the canvas, or null when unknown. */
    public Double pixelMm() { return pixelMm; }
}
