package org.treps.ui;

import java.util.ArrayList;
import java.util.List;
import org.treps.filters.Filter;
import org.treps.filters.FilterChain;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;

/**
 * The chain as the designer edits it: like a {@link FilterChain} but each filter can be switched
 * off without losing its settings. An immutable value, so undo keeps one small record per edit.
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
        for (StrokeFilter f : chain.strokeFilters()) s.add(new Entry(f, true));
        for (TextureFilter f : chain.textureFilters()) t.add(new Entry(f, true));
        return new ChainDraft(s, t, chain.strokeAlpha());
    }

    List<Entry> side(Side side) { return side == Side.STROKE ? strokes : textures; }

    ChainDraft withSide(Side side, List<Entry> entries) {
        return side == Side.STROKE ? new ChainDraft(entries, textures, strokeAlpha) : new ChainDraft(strokes, entries, strokeAlpha);
    }

    ChainDraft withStrokeAlpha(double alpha) { return new ChainDraft(strokes, textures, alpha); }

    /**
     * The chain a build runs: the switched-on filters in order.
     * @throws IllegalArgumentException when the order is one the chain refuses (a filter after NormalMap that cannot follow it)
     */
    FilterChain toChain() {
        List<StrokeFilter> s = new ArrayList<>();
        for (Entry e : strokes) if (e.enabled()) s.add((StrokeFilter) e.filter());
        List<TextureFilter> t = new ArrayList<>();
        for (Entry e : textures) if (e.enabled()) t.add((TextureFilter) e.filter());
        return new FilterChain(s, t, strokeAlpha);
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
