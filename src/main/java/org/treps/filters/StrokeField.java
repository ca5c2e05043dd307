package org.treps.filters;

import java.util.Objects;
import org.treps.model.RgbaImage;

/**
 * What a stroke filter reads and returns: the stroke's colour image (never changed), its coverage
 * (alpha 0..1), its grayscale, and the working value the chain has built so far (at the end of the
 * chain, the stroke's height stamp). All three planes are row-major {@code width*height} floats.
 * The arrays are shared between fields and must be treated as read-only; filters build new ones.
 * A field is meant for one thread at a time (the compositor gives each stroke to one worker).
 */
public final class StrokeField {
    private final RgbaImage colour;
    private final StrokeInfo info;
    private final float[] coverage;
    private float[] gray;
    private float[] value;

    private StrokeField(RgbaImage colour, StrokeInfo info, float[] coverage, float[] gray, float[] value) {
        this.colour = colour;
        this.info = info;
        this.coverage = coverage;
        this.gray = gray;
        this.value = value;
    }

    /**
     * A fresh field for a stroke: coverage is its alpha; gray and value are the average of R, G, B
     * seen over a black canvas (so the stroke outline is an edge, as in the seed's transparent PNGs).
     */
    public static StrokeField of(RgbaImage colour, StrokeInfo info) {
        Objects.requireNonNull(info, "info");
        int[] px = colour.pixels();
        float[] coverage = new float[px.length];
        for (int i = 0; i < px.length; i++) coverage[i] = (px[i] >>> 24) / 255f;
        // gray and value are made on first use: chains usually start with their own Grayscale
        return new StrokeField(colour, info, coverage, null, null);
    }

    /** The same stroke with a new working value (the filter hands over {@code newValue}). */
    public StrokeField withValue(float[] newValue) {
        checkLength(newValue);
        return new StrokeField(colour, info, coverage, gray(), newValue);
    }

    /** The same stroke with a new grayscale, which also becomes the working value. */
    public StrokeField withGray(float[] newGray) {
        checkLength(newGray);
        return new StrokeField(colour, info, coverage, newGray, newGray);
    }

    private void checkLength(float[] a) {
        if (a.length != coverage.length)
            throw new IllegalArgumentException("need " + coverage.length + " values for " + width() + "x" + height() + ", got " + a.length);
    }

    public int width() { return colour.width(); }
    public int height() { return colour.height(); }
    public RgbaImage colour() { return colour; }
    public StrokeInfo info() { return info; }
    /** Alpha 0..1 per pixel. Read-only. */
    public float[] coverage() { return coverage; }
    /** The stroke's grayscale 0..1 (the last Grayscale filter's, or the average). Read-only. */
    public float[] gray() {
        if (gray == null) initialGray();
        return gray;
    }
    /** The working value, 0..1 by convention. Read-only. */
    public float[] value() {
        if (value == null) initialGray();
        return value;
    }

    /** A field belongs to one thread at a time; a racing second call would only recompute the same array. */
    private void initialGray() {
        float[] g = Grayscale.Mode.AVERAGE.gray(colour);
        gray = g;
        value = g;
    }
}
