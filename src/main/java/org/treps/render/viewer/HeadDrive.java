package org.treps.render.viewer;

import java.util.Objects;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.DoubleFunction;
import org.treps.render.Light;

/**
 * What moves a viewer's view and first light from outside it: an offset source (a head tracker, through
 * {@link ViewerOffset}) with its {@link HeadCoupling}, and the light sweep of a kiosk without a camera. Source and
 * sweep are replaced as one {@link Drivers} value, so a frame never takes the old sweep's light with the new head's
 * view. The viewer asks once per frame ({@link #drivers}, {@link #sweptLight}) and applies what it gets; it calls the
 * setters under its own lock, which is what makes a hand-over and an offset being applied exclude each other.
 */
final class HeadDrive {
    /** The offset source and the light sweep of one moment; either may be null. */
    record Drivers(ViewerOffset.Source offsets, DoubleFunction<Light> sweep) {}

    private volatile Drivers drivers = new Drivers(null, null);
    private volatile HeadCoupling coupling = HeadCoupling.DEFAULT;
    private final AtomicLong offsetChanges = new AtomicLong();
    private final long started = System.nanoTime();
    /** Wakes the viewer's frame behaviour: a new driver or offset wants a frame now. */
    private final Runnable wake;

    HeadDrive(Runnable wake) {
        this.wake = wake;
    }

    Drivers drivers() { return drivers; }

    HeadCoupling coupling() { return coupling; }

    /** Source, coupling and sweep at once; a notifying source is told to call {@code changed} on each new offset. */
    void handOver(ViewerOffset.Source source, HeadCoupling how, DoubleFunction<Light> sweep, Runnable changed) {
        coupling = Objects.requireNonNull(how);
        drivers = new Drivers(source, sweep);
        if (source instanceof ViewerOffset.Notifying n) n.whenChanged(changed);
        wake.run();
    }

    void setSweep(DoubleFunction<Light> path) {
        drivers = new Drivers(drivers.offsets(), path);
        wake.run();   // a sweep needs frames continuously; none, and the viewer may rest
    }

    /** Sets the sweep to {@code next} only while {@code expected} is the one running; says whether it did. */
    boolean replaceSweep(DoubleFunction<Light> expected, DoubleFunction<Light> next) {
        if (drivers.sweep() != expected) return false;
        setSweep(next);
        return true;
    }

    /** A new offset is waiting. Any thread, never blocks. */
    void offsetChanged() {
        offsetChanges.incrementAndGet();
        wake.run();
    }

    long offsetChanges() { return offsetChanges.get(); }

    /** Whether frames must come one after another: a moving sweep, or a source that must be polled. Any thread. */
    boolean freeRuns() {
        Drivers d = drivers;
        return d.sweep() != null || d.offsets() != null && !(d.offsets() instanceof ViewerOffset.Notifying);
    }

    /** Where {@code d}'s sweep puts the light now, or null when it has none. */
    Light sweptLight(Drivers d) {
        return d.sweep() == null ? null : d.sweep().apply((System.nanoTime() - started) / 1e9);
    }
}
