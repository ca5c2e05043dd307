package org.treps.ui;

import java.util.Locale;
import org.treps.filters.Param;

/** What the rows of a filter tree stand for. */
final class FilterNodes {
    private FilterNodes() {}

    /** A filter row: its position in its list and its entry. */
    record FilterRow(int index, ChainDraft.Entry entry) {
        @Override public String toString() {
            return (index + 1) + ". " + entry.filter().name() + (entry.enabled() ? "" : "  (off)");
        }
    }

    /** A parameter row under a filter row. */
    record ParamRow(int filterIndex, Param param, Object value) {
        @Override public String toString() {
            return param.name() + ": " + text(param, value);
        }
    }

    static String text(Param p, Object value) {
        String v;
        if (value instanceof Enum<?> e) v = e.name().toLowerCase(Locale.ROOT);
        else if (value instanceof Double d) v = String.format(Locale.ROOT, "%.3f", d).replaceAll("0+$", "").replaceAll("\\.$", "");
        else v = String.valueOf(value);
        return p.unit().isEmpty() ? v : v + " " + p.unit();
    }
}
