package org.treps.compose;

import java.util.List;
import java.util.Locale;

/** Per-step times of a build in the order they ran, and the wall time of the whole build. */
public record Timings(List<FilterTiming> steps, long totalNanos) {
    public Timings {
        steps = List.copyOf(steps);
    }

    public double totalMillis() { return totalNanos / 1e6; }

    /** One line per step and a total line, as `treps build` prints them. */
    public String format() {
        StringBuilder b = new StringBuilder();
        for (FilterTiming t : steps)
            b.append(String.format(Locale.ROOT, "  %-8s %-24s %10.1f ms%s%n", t.stage(), t.step(), t.millis(),
                    t.runs() > 1 ? "  (" + t.runs() + " runs, summed)" : ""));
        b.append(String.format(Locale.ROOT, "  %-33s %10.1f ms%n", "total (wall)", totalMillis()));
        return b.toString();
    }
}
