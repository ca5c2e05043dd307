package org.treps.filters;

import java.util.ArrayList;
import java.util.List;

/** Every filter kind TRePS knows, by name: the one list the GUI menus, the chain XML and the CLI read. */
public final class Filters {
    private static final List<FilterType<?>> ALL = List.of(
            Grayscale.TYPE, Blur.TYPE, Emboss.TYPE, EdgeDetector.TYPE, DifferenceOfGaussians.TYPE,
            PaintBuildup.TYPE, Invert.TYPE, ScaleOffset.TYPE, Threshold.TYPE, Clamp.TYPE, NormalMapFilter.TYPE);

    private Filters() {}

    public static List<FilterType<?>> all() { return ALL; }

    /** The kind named {@code name} (case-sensitive, as in chain files), or null. */
    public static FilterType<?> byName(String name) {
        for (FilterType<?> t : ALL) if (t.name().equals(name)) return t;
        return null;
    }

    public static List<String> names() {
        List<String> out = new ArrayList<>();
        for (FilterType<?> t : ALL) out.add(t.name());
        return out;
    }
}
