package org.treps.robustness;

import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Param;

/**
 * Random chain files: random filters in random order in both sections, each parameter a random value within its
 * declared range (the ends included often), now and then switched off ({@code enabled="false"}). Mostly filters that may run where they are put; now and then one
 * that may not, so the refusal path is exercised too.
 */
final class RandomChains {
    private RandomChains() {}

    static String xml(SplittableRandom r) {
        StringBuilder b = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<chain version=\"1\"");
        if (r.nextInt(4) > 0) b.append(" strokeAlpha=\"").append(number(r, 0, 1)).append('"');
        b.append(">\n  <strokes>\n");
        int strokes = r.nextInt(6);
        for (int i = 0; i < strokes; i++) filter(b, pick(r, true), r);
        b.append("  </strokes>\n  <texture>\n");
        int texture = r.nextInt(7);
        for (int i = 0; i < texture; i++) filter(b, pick(r, false), r);
        return b.append("  </texture>\n</chain>\n").toString();
    }

    private static FilterType<?> pick(SplittableRandom r, boolean strokes) {
        List<FilterType<?>> all = Filters.all();
        while (true) {
            FilterType<?> t = all.get(r.nextInt(all.size()));
            if (r.nextInt(12) == 0 || (strokes ? t.stroke() : t.texture())) return t;
        }
    }

    private static void filter(StringBuilder b, FilterType<?> t, SplittableRandom r) {
        b.append("    <filter name=\"").append(t.name()).append('"');
        int on = r.nextInt(8);
        if (on == 0) b.append(" enabled=\"false\"");
        else if (on == 1) b.append(" enabled=\"true\"");
        b.append('>');
        for (Param p : t.params())
            if (r.nextInt(5) > 0) b.append("<param name=\"").append(p.name()).append("\" value=\"").append(value(p, r)).append("\"/>");
        b.append("</filter>\n");
    }

    private static String value(Param p, SplittableRandom r) {
        return switch (p.kind()) {
            case INT -> Integer.toString(r.nextInt((int) p.min(), (int) p.max() + 1));
            case DOUBLE -> number(r, p.min(), p.max());
            case BOOLEAN -> Boolean.toString(r.nextBoolean());
            case ENUM -> p.choices().get(r.nextInt(p.choices().size()));
        };
    }

    private static String number(SplittableRandom r, double min, double max) {
        int end = r.nextInt(6);
        double v = end == 0 ? min : end == 1 ? max : min + (max - min) * r.nextDouble();
        return String.format(Locale.ROOT, "%s", v);
    }
}
