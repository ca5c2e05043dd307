package org.treps.model;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.function.Supplier;

/**
 * A painting: its canvas size, its finished colour image and its strokes in paint order.
 * A plain image is a painting with no strokes. The colour image is decoded when first asked for.
 */
public final class Painting {
    private final String name;
    private final Path source;
    private final List<Path> files;
    private final int width;
    private final int height;
    private final Supplier<RgbaImage> colour;
    private final StrokeSource strokes;
    private volatile RgbaImage colourCache;
    private final DeepImage deepColour;
    private final MeasuredSurface measured;

    /**
     * @param source the folder or file it was read from, or null for a painting made in memory
     * @param colour decodes the colour image (width x height) on first use; called at most once
     */
    public Painting(String name, Path source, int width, int height, Supplier<RgbaImage> colour, StrokeSource strokes) {
        this(name, source, source == null ? List.of() : List.of(source), width, height, colour, strokes);
    }

    /**
     * @param files every file the painting is read from, {@code source} included (for a stroke painting:
     *              the folder, painting.xml, the colour image and every atlas page); see {@link #files()}
     */
    public Painting(String name, Path source, List<Path> files, int width, int height, Supplier<RgbaImage> colour, StrokeSource strokes) {
        this(name, source, files, width, height, colour, strokes, null);
    }

    private Painting(String name, Path source, List<Path> files, int width, int height, Supplier<RgbaImage> colour, StrokeSource strokes,
            DeepImage deepColour) {
        this(name, source, files, width, height, colour, strokes, deepColour, null);
    }

    private Painting(String name, Path source, List<Path> files, int width, int height, Supplier<RgbaImage> colour, StrokeSource strokes,
            DeepImage deepColour, MeasuredSurface measured) {
        Sizes.check(width, height);
        this.measured = measured;
        if (deepColour != null && (deepColour.width() != width || deepColour.height() != height))
            throw new IllegalArgumentException("deep colour is " + deepColour.width() + "x" + deepColour.height() + ", painting " + width + "x" + height);
        this.deepColour = deepColour;
        this.name = Objects.requireNonNull(name, "name");
        this.source = source;
        this.files = List.copyOf(files);
        this.width = width;
        this.height = height;
        this.colour = Objects.requireNonNull(colour, "colour");
        this.strokes = Objects.requireNonNull(strokes, "strokes");
    }

    /** A plain image: no strokes; its grayscale is the starting height. */
    public static Painting ofImage(String name, Path source, RgbaImage image) {
        return ofImage(name, source, image, null);
    }

    /**
     * A plain image read with more than 8 bits a channel: {@code deep} (same size, may be null) is what
     * its starting height is taken from, {@code image} its colour.
     */
    public static Painting ofImage(String name, Path source, RgbaImage image, DeepImage deep) {
        return new Painting(name, source, source == null ? List.of() : List.of(source), image.width(), image.height(), () -> image,
                StrokeSource.EMPTY, deep);
    }

    /**
     * A plain image read at full depth, whose 8-bit colour is made from {@code deep} only when first asked for:
     * a `treps mesh` to STL of a 16-bit height map never needs it.
     */
    public static Painting ofDeepImage(String name, Path source, DeepImage deep, Supplier<RgbaImage> colour) {
        return new Painting(name, source, source == null ? List.of() : List.of(source), deep.width(), deep.height(), colour,
                StrokeSource.EMPTY, deep);
    }

    /**
     * A capture: its albedo as the colour, no strokes, and the measured normal and height maps (the same size)
     * that builds use instead of the colour image's grayscale.
     *
     * @param files every file it is read from, the folder first
     */
    public static Painting ofMeasured(String name, Path folder, List<Path> files, int width, int height, Supplier<RgbaImage> albedo,
            MeasuredSurface measured) {
        return new Painting(name, folder, files, width, height, albedo, StrokeSource.EMPTY, null, Objects.requireNonNull(measured, "measured"));
    }

    /** The measured surface of a capture, or null for a painting whose surface is built. */
    public MeasuredSurface measured() { return measured; }

    /** The colour at full depth when the plain image had more than 8 bits a channel, else null. */
    public DeepImage deepColour() { return deepColour; }

    public String name() { return name; }
    /** Where it was read from, or null. */
    public Path source() { return source; }
    /** Every file it is read from, {@link #source()} first; what no export may replace (io.InputFiles). Empty when made in memory. */
    public List<Path> files() { return files; }
    public int width() { return width; }
    public int height() { return height; }

    public RgbaImage colour() {
        RgbaImage c = colourCache;
        if (c == null) {
            synchronized (this) {
                c = colourCache;
                if (c == null) {
                    c = colour.get();
                    if (c.width() != width || c.height() != height)
                        throw new BadInputException(source, "colour image is " + c.width() + "x" + c.height()
                                + " but the painting is " + width + "x" + height);
                    colourCache = c;
                }
            }
        }
        return c;
    }

    public StrokeSource strokeSource() { return strokes; }
    public boolean hasStrokes() { return strokes.count() > 0; }

    /**
     * True for a plain image (its grayscale is the starting height), false for a stroke painting, even
     * one whose stroke list is empty (an unpainted canvas, which builds flat).
     */
    public boolean isPlainImage() { return strokes == StrokeSource.EMPTY; }
    public int strokeCount() { return strokes.count(); }
    public StrokeStats stats() { return strokes.stats(); }

    /** Opens the strokes back to front; close the cursor when done. */
    public StrokeCursor strokes() { return strokes.open(); }

    @Override public String toString() { return "Painting[" + name + " " + width + "x" + height + ", " + strokes.count() + " strokes]"; }
}
