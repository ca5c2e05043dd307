package org.treps.model;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.TreeSet;

/** A painting's strokes, back to front. Each {@link #open()} starts again from the first stroke. */
public interface StrokeSource {
    StrokeStats stats();

    default int count() { return stats().strokes(); }

    StrokeCursor open();

    StrokeSource EMPTY = inMemory(List.of(), 0);

    /** Strokes already in memory (tests, the painterly renderer, small paintings). */
    static StrokeSource inMemory(List<? extends Stroke> strokes, int atlasPages) {
        List<Stroke> copy = List.copyOf(strokes);
        int simple = 0;
        TreeSet<Integer> layers = new TreeSet<>();
        for (Stroke s : copy) {
            if (s instanceof SimpleStroke) simple++;
            if (s.hasLayer()) layers.add(s.layer());
        }
        StrokeStats stats = new StrokeStats(copy.size(), simple, copy.size() - simple, atlasPages, layers);
        return new StrokeSource() {
            @Override public StrokeStats stats() { return stats; }
            @Override public StrokeCursor open() {
                Iterator<Stroke> it = new ArrayList<>(copy).iterator();
                return new StrokeCursor() {
                    @Override public boolean hasNext() { return it.hasNext(); }
                    @Override public Stroke next() { return it.next(); }
                    @Override public void close() {}
                };
            }
        };
    }
}
