package org.treps.filters;

/** What a stroke filter knows about a stroke besides its pixels: its id and its place in paint order. */
public record StrokeInfo(int id, int index, int total) {
    public StrokeInfo {
        if (total < 1) throw new IllegalArgumentException("total stroke count must be at least 1, was " + total);
        if (index < 0 || index >= total)
            throw new IllegalArgumentException("paint-order index " + index + " lies outside 0.." + (total - 1));
    }

    /** Position in paint order from 0 (first, bottom) to 1 (last, top); a lone stroke is 1. */
    public double position() {
        return total == 1 ? 1.0 : (double) index / (total - 1);
    }
}
