package org.treps.model;

import java.util.SortedSet;
import java.util.TreeSet;

/** What a stroke list holds, counted without keeping the strokes. */
public record StrokeStats(int strokes, int simpleStrokes, int smoothStrokes, int atlasPages, SortedSet<Integer> layers) {
    public StrokeStats {
        layers = java.util.Collections.unmodifiableSortedSet(new TreeSet<>(layers));
    }

    public static final StrokeStats NONE = new StrokeStats(0, 0, 0, 0, new TreeSet<>());
}
