package org.treps.cli;

import java.io.PrintWriter;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * How long each step of {@code treps demo} took, so that a newcomer sees where the minute goes: the
 * launcher's steps (installing system packages, building the jar with Maven) come in through the
 * environment variable {@value #LAUNCHER_VARIABLE} ({@code apt=US maven=US launched=EPOCH_US}, in
 * microseconds), the JVM's start is the time from the launcher's exec to the first step here, and the
 * demo's own steps are timed as they run.
 */
final class DemoSteps {
    static final String LAUNCHER_VARIABLE = "TREPS_LAUNCH_STEPS";

    private final Map<String, Double> seconds = new LinkedHashMap<>();
    private long mark = System.nanoTime();

    /** Starts the clock; the launcher's steps, when it passed them, come first. */
    static DemoSteps start(String launcherSteps) {
        DemoSteps steps = new DemoSteps();
        if (launcherSteps == null) return steps;
        Map<String, Long> values = new LinkedHashMap<>();
        for (String part : launcherSteps.trim().split("\\s+")) {
            int eq = part.indexOf('=');
            if (eq <= 0) continue;
            try {
                values.put(part.substring(0, eq), Long.parseLong(part.substring(eq + 1)));
            } catch (NumberFormatException e) {
                // a hand-set variable that is not ours: leave that step out
            }
        }
        if (values.containsKey("apt")) steps.seconds.put("apt (system packages)", values.get("apt") / 1e6);
        if (values.containsKey("maven")) steps.seconds.put("Maven (build the jar)", values.get("maven") / 1e6);
        if (values.containsKey("launched")) {
            long nowMicros = System.currentTimeMillis() * 1000;
            double start = (nowMicros - values.get("launched")) / 1e6;
            if (start >= 0 && start < 600) steps.seconds.put("JVM start", start);
        }
        return steps;
    }

    /** Ends the step running since the last call (or the start) and names it. */
    void done(String step) {
        long now = System.nanoTime();
        seconds.merge(step, (now - mark) / 1e9, Double::sum);
        mark = now;
    }

    Map<String, Double> seconds() { return seconds; }

    void print(PrintWriter out) {
        out.println("steps:");
        double total = 0;
        for (Map.Entry<String, Double> e : seconds.entrySet()) {
            out.printf(Locale.ROOT, "  %-24s %7.2f s%n", e.getKey(), e.getValue());
            total += e.getValue();
        }
        out.printf(Locale.ROOT, "  %-24s %7.2f s%n", "total", total);
        out.flush();
    }
}
