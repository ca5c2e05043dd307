package org.treps.track;

/**
 * What every tracker's event says, whether one camera's ({@link TrackingEvent}) or several cameras' fused
 * ({@link FusedEvent}): enough for a kiosk to count visitors and tell frames arriving.
 */
public interface HeadEvent {
    /** Index of the (newest) frame behind the event, -1 before any. */
    int frameIndex();

    /** Whether a visitor's face was seen at this moment. */
    boolean detected();

    /** What the smoothed eye is doing: tracking, holding, easing back, resting. */
    TrackState state();
}
