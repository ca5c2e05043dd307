package org.treps.compose.relief;

import org.treps.filters.FilterChain;
import org.treps.filters.NormalMapFilter;

/**
 * The one depth the lit normals, shadows, parallax and occlusion share: a height of 1 stands this many pixels of
 * the colour image above the canvas. By default it is the chain's NormalMap strength, which is exactly the scale
 * the normals were computed with (z = strength · h), so every relief effect describes the same surface.
 */
public final class ReliefDepth {
    /** The presets' NormalMap strength, used when nothing says otherwise (e.g. maps read from files). */
    public static final double DEFAULT_PX = new NormalMapFilter().strength();

    private ReliefDepth() {}

    /** The depth {@code chain}'s NormalMap filter implies, or {@link #DEFAULT_PX} when it has none switched on. */
    public static double of(FilterChain chain) {
        NormalMapFilter n = chain.normalMapFilter();
        return n == null ? DEFAULT_PX : n.strength();
    }
}
