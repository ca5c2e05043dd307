package org.treps.model;

/**
 * An image read with more than 8 bits a channel (a 16-bit gray or RGB PNG), kept beside a plain-image
 * painting's 8-bit colour so its grayscale can start the height field at full depth: cut to 8 bits, a
 * gentle ramp becomes terraces. Samples are 0..65535, interleaved by pixel: gray, gray + alpha, RGB or
 * RGBA ({@link #bands()} 1 to 4), rows top to bottom.
 */
public final class DeepImage {
    private final int width;
    private final int height;
    private final int bands;
    private final char[] samples;

    /** Wraps {@code samples} (unsigned 16-bit values, as char) without copying; the caller hands over ownership. */
    public DeepImage(int width, int height, int bands, char[] samples) {
        Sizes.check(width, height);
        if (bands < 1 || bands > 4) throw new IllegalArgumentException("bands must be 1 to 4, was " + bands);
        if (samples.length != (long) width * height * bands)
            throw new IllegalArgumentException("need " + (long) width * height * bands + " samples, got " + samples.length);
        this.width = width;
        this.height = height;
        this.bands = bands;
        this.samples = samples;
    }

    public int width() { return width; }
    public int height() { return height; }
    /** 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA. */
    public int bands() { return bands; }
    public boolean isGray() { return bands <= 2; }
    public boolean hasAlpha() { return bands == 2 || bands == 4; }

    /** Band {@code band} of pixel {@code i} (row-major), 0..65535. */
    public int sample(int i, int band) { return samples[i * bands + band]; }

    @Override public String toString() { return "DeepImage[" + width + "x" + height + ", " + bands + " bands]"; }
}
