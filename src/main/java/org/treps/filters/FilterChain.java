package org.treps.filters;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * What turns a painting into a surface: stroke filters run on every stroke (their last output is the
 * stroke's height stamp), each stamp is blended onto the canvas with {@code strokeAlpha} times the
 * stroke's coverage, then texture filters run on the whole field. At most one NormalMap filter; the
 * texture filters after it act on the normal map and must be {@link NormalsFilter}s.
 * <p>
 * A filter can be switched off: it stays in the chain with its settings (a designer's chain file keeps
 * it) but a build skips it. {@code disabledStrokes} and {@code disabledTextures} hold the positions of
 * the switched-off filters in the two lists; the NormalMap rules above apply to the switched-on ones,
 * since only they run.
 *
 * @param strokeAlpha 0..1: below 0.5 many strokes build up; 1 means the top stroke wins
 */
public record FilterChain(List<StrokeFilter> strokeFilters, List<TextureFilter> textureFilters, double strokeAlpha,
                          Set<Integer> disabledStrokes, Set<Integer> disabledTextures) {
    public static final double DEFAULT_STROKE_ALPHA = 0.5;
    public static final FilterChain EMPTY = new FilterChain(List.of(), List.of(), DEFAULT_STROKE_ALPHA);

    public FilterChain {
        strokeFilters = List.copyOf(strokeFilters);
        textureFilters = List.copyOf(textureFilters);
        disabledStrokes = positions(disabledStrokes, strokeFilters.size(), "disabledStrokes");
        disabledTextures = positions(disabledTextures, textureFilters.size(), "disabledTextures");
        if (!(strokeAlpha >= 0 && strokeAlpha <= 1))
            throw new IllegalArgumentException("strokeAlpha: " + strokeAlpha + " lies outside 0..1");
        for (StrokeFilter f : strokeFilters)
            if (!f.type().stroke()) throw new IllegalArgumentException(f.name() + " cannot run on strokes");
        boolean afterNormals = false;
        for (int i = 0; i < textureFilters.size(); i++) {
            TextureFilter f = textureFilters.get(i);
            if (!f.type().texture()) throw new IllegalArgumentException(f.name() + " cannot run on the whole height field");
            if (disabledTextures.contains(i)) continue;
            if (f instanceof NormalMapFilter) {
                if (afterNormals) throw new IllegalArgumentException("a chain holds at most one NormalMap filter");
                afterNormals = true;
            } else if (afterNormals && !(f instanceof NormalsFilter)) {
                throw new IllegalArgumentException(f.name() + " follows NormalMap but cannot act on a normal map; put it before NormalMap");
            }
        }
    }

    /** A chain with every filter switched on. */
    public FilterChain(List<StrokeFilter> strokeFilters, List<TextureFilter> textureFilters, double strokeAlpha) {
        this(strokeFilters, textureFilters, strokeAlpha, Set.of(), Set.of());
    }

    public FilterChain(List<StrokeFilter> strokeFilters, List<TextureFilter> textureFilters) {
        this(strokeFilters, textureFilters, DEFAULT_STROKE_ALPHA);
    }

    /** Whether a build runs any stroke filter (a switched-off one does not count). */
    public boolean hasStrokeFilters() { return strokeFilters.size() > disabledStrokes.size(); }

    public boolean strokeEnabled(int index) { return !disabledStrokes.contains(index); }

    public boolean textureEnabled(int index) { return !disabledTextures.contains(index); }

    /** Whether some filter is switched off. */
    public boolean hasDisabled() { return !disabledStrokes.isEmpty() || !disabledTextures.isEmpty(); }

    /** The chain a build runs: the switched-on filters in their order, nothing switched off. */
    public FilterChain enabledOnly() {
        if (!hasDisabled()) return this;
        return new FilterChain(kept(strokeFilters, disabledStrokes), kept(textureFilters, disabledTextures), strokeAlpha);
    }

    /** The chain's switched-on NormalMap filter, or null when it has none. */
    public NormalMapFilter normalMapFilter() {
        for (int i = 0; i < textureFilters.size(); i++)
            if (textureFilters.get(i) instanceof NormalMapFilter n && textureEnabled(i)) return n;
        return null;
    }

    public FilterChain withStrokeAlpha(double alpha) {
        return new FilterChain(strokeFilters, textureFilters, alpha, disabledStrokes, disabledTextures);
    }

    /** New stroke filters, all switched on (the old positions mean nothing for a new list). */
    public FilterChain withStrokeFilters(List<StrokeFilter> filters) {
        return new FilterChain(filters, textureFilters, strokeAlpha, Set.of(), disabledTextures);
    }

    /** New texture filters, all switched on. */
    public FilterChain withTextureFilters(List<TextureFilter> filters) {
        return new FilterChain(strokeFilters, filters, strokeAlpha, disabledStrokes, Set.of());
    }

    @Override public String toString() {
        return "FilterChain[strokes " + names(strokeFilters, disabledStrokes) + ", texture " + names(textureFilters, disabledTextures)
                + ", alpha " + strokeAlpha + "]";
    }

    private static Set<Integer> positions(Set<Integer> given, int size, String what) {
        Set<Integer> out = given == null ? Set.of() : Set.copyOf(given);
        for (int i : out)
            if (i < 0 || i >= size) throw new IllegalArgumentException(what + ": position " + i + " lies outside 0.." + (size - 1));
        return out;
    }

    private static <F> List<F> kept(List<F> filters, Set<Integer> off) {
        List<F> out = new ArrayList<>();
        for (int i = 0; i < filters.size(); i++) if (!off.contains(i)) out.add(filters.get(i));
        return out;
    }

    private static String names(List<? extends Filter> fs, Set<Integer> off) {
        StringBuilder b = new StringBuilder("[");
        for (int i = 0; i < fs.size(); i++)
            b.append(i > 0 ? " > " : "").append(Objects.requireNonNull(fs.get(i)).name()).append(off.contains(i) ? " (off)" : "");
        return b.append(']').toString();
    }
}
