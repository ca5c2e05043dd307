package org.treps.ui;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.treps.filters.Filter;
import org.treps.filters.FilterChain;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;

/**
 * The chain as the designer edits it: a {@link FilterChain} as entries the trees show, each filter
 * switched on or off. An immutable value, so undo keeps one small record per edit.
 */
record ChainDraft(List<Entry> strokes, List<Entry> textures, double strokeAlpha) {
    /** One filter in a tree and whether it takes part in the build. */
    record Entry(Filter filter, boolean enabled) {
        Entry toggled() { return new Entry(filter, !enabled); }
    }

    /** Which of the two trees. */
    enum Side { STROKE, TEXTURE }

    static final ChainDraft EMPTY = new ChainDraft(List.of(), List.of(), FilterChain.DEFAULT_STROKE_ALPHA);

    ChainDraft {
        strokes = List.copyOf(strokes);
        textures = List.copyOf(textures);
    }

    static ChainDraft of(FilterChain chain) {
        List<Entry> s = new ArrayList<>(), t = new ArrayList<>();
        for (int i = 0; i < chain.strokeFilters().size(); i++) s.add(new Entry(chain.strokeFilters().get(i), chain.strokeEnabled(i)));
        for (int i = 0; i < chain.textureFilters().size(); i++) t.add(new Entry(chain.textureFilters().get(i), chain.textureEnabled(i)));
        return new ChainDraft(s, t, chain.strokeAlpha());
    }

    List<Entry> side(Side side) { return side == Side.STROKE ? strokes : textures; }

    ChainDraft withSide(Side side, List<Entry> entries) {
        return side == Side.STROKE ? new ChainDraft(entries, textures, strokeAlpha) : new ChainDraft(strokes, entries, strokeAlpha);
    }

    ChainDraft withStrokeAlpha(double alpha) { return new ChainDraft(strokes, textures, alpha); }

    /**
     * The chain as a value, switched-off filters included and marked (a build skips them, a saved
     * chain keeps them).
     * @throws IllegalArgumentException when the order is one the chain refuses (a filter after NormalMap that cannot follow it)
     */
    FilterChain toChain() {
        List<StrokeFilter> s = new ArrayList<>();
        Set<Integer> sOff = new HashSet<>(), tOff = new HashSet<>();
        for (Entry e : strokes) {
            if (!e.enabled()) sOff.add(s.size());
            s.add((StrokeFilter) e.filter());
        }
        List<TextureFilter> t = new ArrayList<>();
        for (Entry e : textures) {
            if (!e.enabled()) tOff.add(t.size());
            t.add((TextureFilter) e.filter());
        }
        return new FilterChain(s, t, strokeAlpha, sOff, tOff);
    }

    /** Null when the draft makes a valid chain, else the reason in words. */
    String problem() {
        try {
            toChain();
            return null;
        } catch (IllegalArgumentException | ClassCastException e) {
            return e.getMessage();
        }
    }
}
