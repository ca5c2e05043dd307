package org.treps.render.viewer;

import java.util.Iterator;
import java.util.function.BooleanSupplier;
import org.jogamp.java3d.Behavior;
import org.jogamp.java3d.WakeupCriterion;
import org.jogamp.java3d.WakeupOnBehaviorPost;
import org.jogamp.java3d.WakeupOnElapsedFrames;
import org.jogamp.java3d.WakeupOr;

/**
 * Runs a viewer's per-frame work ({@code frame}) before the frames Java 3D draws, and decides whether frames are drawn
 * continuously. While {@code continuous} says so (a light sweep moves, or an offset source must be polled) it wakes
 * on every frame, which makes Java 3D free-run; otherwise its frame wakeup is passive, so Java 3D draws only when the
 * scene changes (a mouse drag, a key, new maps) and when {@link #nudge()} says a new head position is waiting. A
 * free-running viewer makes a head-tracker event wait for the frame being drawn and then a whole frame, and its
 * frames take the cores the tracker needs (docs/performance.md, "Event-driven frames").
 */
final class FrameTick extends Behavior {
    private static final int NUDGE = 1;
    private final Runnable frame;
    private final BooleanSupplier continuous;
    private WakeupOr everyFrame, onChange;

    FrameTick(Runnable frame, BooleanSupplier continuous) {
        this.frame = frame;
        this.continuous = continuous;
    }

    @Override public void initialize() {
        // each WakeupOr gets criteria of its own: Java 3D links a criterion to the condition that holds it
        everyFrame = new WakeupOr(new WakeupCriterion[] {new WakeupOnElapsedFrames(0), new WakeupOnBehaviorPost(this, NUDGE)});
        onChange = new WakeupOr(new WakeupCriterion[] {new WakeupOnElapsedFrames(0, true), new WakeupOnBehaviorPost(this, NUDGE)});
        wakeupOn(next());
    }

    @Override public void processStimulus(Iterator<WakeupCriterion> criteria) {
        frame.run();
        wakeupOn(next());
    }

    private WakeupOr next() { return continuous.getAsBoolean() ? everyFrame : onChange; }

    /**
     * Runs the frame work in the behaviour scheduler's next pass (so its scene changes land in one frame together)
     * and re-decides between free-running and drawing on change; any thread, a no-op until the tick is live.
     */
    void nudge() {
        if (isLive()) postId(NUDGE);
    }
}
