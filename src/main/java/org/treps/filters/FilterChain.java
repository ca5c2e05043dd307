package org.treps.filters;

import java.util.List;
import java.util.Objects;

/**
 * What turns a painting into a surface: stroke filters run on every stroke (their last output is the
 * stroke's height stamp), each stamp is blended onto the canvas with {@code strokeAlpha} times the
 * stroke's coverage, then texture filters run on the whole field. At most one NormalMap filter; the
 * texture filters after it act on the normal map and must be {@link NormalsFilter}s.
 *
 * @param strokeAlpha 0..1: below 0.5 many strokes build up; 1 means the top stroke wins
 */
public record FilterChain(List<StrokeFilter> strokeFilters, List<TextureFilter> textureFilters, double strokeAlpha) {
    public static final double DEFAULT_STROKE_ALPHA = 0.5;
    public static final FilterChain EMPTY = new FilterChain(List.of(), List.of(), DEFAULT_STROKE_ALPHA);

    public FilterChain {
        strokeFilters = List.copyOf(strokeFilters);
        textureFilters = List.copyOf(textureFilters);
        if (!(strokeAlpha >= 0 && strokeAlpha <= 1))
            throw new IllegalArgumentException("strokeAlpha: " + strokeAlpha + " lies outside 0..1");
        for (StrokeFilter f : strokeFilters)
            if (!f.type().stroke()) throw new IllegalArgumentException(f.name() + " cannot run on strokes");
        boolean afterNormals = false;
        for (TextureFilter f : textureFilters) {
            if (!f.type().texture()) throw new IllegalArgumentException(f.name() + " cannot run on the whole height field");
            if (f instanceof NormalMapFilter) {
                if (afterNormals) throw new IllegalArgumentException("a chain holds at most one NormalMap filter");
                afterNormals = true;
            } else if (afterNormals && !(f instanceof NormalsFilter)) {
                throw new IllegalArgumentException(f.name() + " follows NormalMap but cannot act on a normal map; put it before NormalMap");
            }
        }
    }

    public FilterChain(List<StrokeFilter> strokeFilters, List<TextureFilter> textureFilters) {
        this(strokeFilters, textureFilters, DEFAULT_STROKE_ALPHA);
    }

    public boolean hasStrokeFilters() { return !strokeFilters.isEmpty(); }

    /** The chain's NormalMap filter, or null when it has none. */
    public NormalMapFilter normalMapFilter() {
        for (TextureFilter f : textureFilters) if (f instanceof NormalMapFilter n) return n;
        return null;
    }

    public FilterChain withStrokeAlpha(double alpha) {
        return new FilterChain(strokeFilters, textureFilters, alpha);
    }

    public FilterChain withStrokeFilters(List<StrokeFilter> filters) {
        return new FilterChain(filters, textureFilters, strokeAlpha);
    }

    public FilterChain withTextureFilters(List<TextureFilter> filters) {
        return new FilterChain(strokeFilters, filters, strokeAlpha);
    }

    @Override public String toString() {
        return "FilterChain[strokes " + names(strokeFilters) + ", texture " + names(textureFilters) + ", alpha " + strokeAlpha + "]";
    }

    private static String names(List<? extends Filter> fs) {
        StringBuilder b = new StringBuilder("[");
        for (Filter f : fs) b.append(b.length() > 1 ? " > " : "").append(Objects.requireNonNull(f).name());
        return b.append(']').toString();
    }
}
