package org.treps.compose;

/**
 * Time spent in one step of a build. For stroke filters {@code nanos} is summed over all strokes and
 * threads (CPU time, may exceed the wall time); {@code runs} is how often the step ran.
 *
 * @param stage "strokes", "texture" or "build"
 */
public record FilterTiming(String stage, String step, long nanos, long runs) {
    public double millis() { return nanos / 1e6; }
}
