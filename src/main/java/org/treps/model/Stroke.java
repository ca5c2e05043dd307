package org.treps.model;

import java.util.Objects;

/**
 * One brush stroke: where its image lies in an atlas page and where it lands on the canvas.
 * Its RGBA image is read on demand, so a painting of a million strokes never holds them all.
 * Equality covers the stroke's data, not where its pixels come from.
 */
public abstract sealed class Stroke permits SimpleStroke, SmoothStroke {
    /** Layer value of a stroke that names none. */
    public static final int NO_LAYER = -1;

    private final int id;
    private final int index;
    private final int x;
    private final int y;
    private final int width;
    private final int height;
    private final int atlasPage;
    private final int sourceX;
    private final int sourceY;
    private final int layer;
    private final StrokeImageSource images;

    protected Stroke(Placement p, StrokeImageSource images) {
        if (p.id() < 0) throw new IllegalArgumentException("stroke id must be non-negative, was " + p.id());
        if (p.width() <= 0 || p.height() <= 0)
            throw new IllegalArgumentException("stroke " + p.id() + ": size " + p.width() + "x" + p.height() + " is not positive");
        this.id = p.id();
        this.index = p.index();
        this.x = p.x();
        this.y = p.y();
        this.width = p.width();
        this.height = p.height();
        this.atlasPage = p.atlasPage();
        this.sourceX = p.sourceX();
        this.sourceY = p.sourceY();
        this.layer = p.layer();
        this.images = Objects.requireNonNull(images, "images");
    }

    /**
     * The geometry every stroke has. {@code index} is the 0-based position in paint order
     * (back to front); {@code x,y} the canvas position of the image's top-left corner (may be off-canvas).
     */
    public record Placement(int id, int index, int x, int y, int width, int height,
                            int atlasPage, int sourceX, int sourceY, int layer) {
        public Placement withIndex(int newIndex) {
            return new Placement(id, newIndex, x, y, width, height, atlasPage, sourceX, sourceY, layer);
        }
    }

    public int id() { return id; }
    /** 0-based position in paint order; later strokes lie on top. */
    public int index() { return index; }
    public int x() { return x; }
    public int y() { return y; }
    public int width() { return width; }
    public int height() { return height; }
    public int atlasPage() { return atlasPage; }
    public int sourceX() { return sourceX; }
    public int sourceY() { return sourceY; }
    /** The stroke's layer, or {@link #NO_LAYER}. */
    public int layer() { return layer; }
    public boolean hasLayer() { return layer != NO_LAYER; }

    public Placement placement() {
        return new Placement(id, index, x, y, width, height, atlasPage, sourceX, sourceY, layer);
    }

    /** The stroke's pixels (width x height, alpha = coverage), read from its atlas page now. */
    public RgbaImage image() { return images.read(this); }

    protected StrokeImageSource images() { return images; }

    @Override public boolean equals(Object o) {
        return o instanceof Stroke s && s.getClass() == getClass() && s.placement().equals(placement());
    }

    @Override public int hashCode() { return placement().hashCode(); }
}
