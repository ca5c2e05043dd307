package org.treps.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.SortedSet;
import org.treps.model.Painting;
import org.treps.model.StrokeStats;

/** The few lines that describe a painting on a terminal (treps info, treps demo). */
public final class PaintingSummary {
    private PaintingSummary() {}

    /** Label-aligned lines: name, size, stroke counts, atlas pages, layers. */
    public static List<String> lines(Painting p) {
        StrokeStats s = p.stats();
        List<String> out = new ArrayList<>();
        out.add(row("painting", p.name() + (p.source() == null ? "" : " (" + p.source() + ")")));
        out.add(row("width", Integer.toString(p.width())));
        out.add(row("height", Integer.toString(p.height())));
        out.add(row("strokes", Integer.toString(s.strokes())));
        out.add(row("simple", Integer.toString(s.simpleStrokes())));
        out.add(row("smooth", Integer.toString(s.smoothStrokes())));
        out.add(row("atlas pages", Integer.toString(s.atlasPages())));
        out.add(row("layers", s.layers().isEmpty() ? "none" : s.layers().size() + " (" + ranges(s.layers()) + ")"));
        if (p.measured() != null) {
            org.treps.model.MeasuredSurface m = p.measured();
            out.add(row("measured", "normals and height from " + m.photos() + " photos (treps capture)"));
            out.add(row("depth", m.depthMm() == null ? "unknown (captured without --pixel-mm)" : String.format(java.util.Locale.ROOT, "%.3f mm", m.depthMm())));
        }
        return out;
    }

    private static String row(String label, String value) {
        return String.format("%-12s %s", label + ":", value);
    }

    /** 0,1,2,3,7 as "0-3, 7": a painting may use thousands of layer numbers. */
    static String ranges(SortedSet<Integer> values) {
        StringBuilder sb = new StringBuilder();
        Integer start = null, prev = null;
        for (int v : values) {
            if (prev != null && v == prev + 1) {
                prev = v;
                continue;
            }
            if (start != null) append(sb, start, prev);
            start = v;
            prev = v;
        }
        if (start != null) append(sb, start, prev);
        return sb.toString();
    }

    private static void append(StringBuilder sb, int from, int to) {
        if (sb.length() > 0) sb.append(", ");
        sb.append(from);
        if (to > from) sb.append(to == from + 1 ? ", " : "-").append(to);
    }
}
