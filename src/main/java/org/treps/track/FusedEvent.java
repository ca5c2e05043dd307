package org.treps.track;

import java.util.List;
import org.treps.track.WindowEye.Vec;

/**
 * What the several-camera tracker made of one moment: the owner's eye in the screen frame, which cameras saw them and
 * how the position was found. Immutable; published from the fusion to listeners.
 *
 * @param frameIndex       index of the newest frame fused (any camera's)
 * @param timestampNanos   its capture time, on the rig's shared clock
 * @param detected         whether the owner was seen by at least one camera
 * @param state            tracking, holding the last position, easing back to the rest position, or resting there
 * @param eye              the smoothed, blended eye (never null: held or at {@link VisitorFusion#REST} without a visitor)
 * @param rawEye           the eye measured this moment (triangulated, or along one ray), or null when unseen
 * @param cameras          the cameras that saw the owner, ascending
 * @param triangulated     whether two or more cameras placed the eye
 * @param residualM        how far the rays missed the triangulated point (RMS, metres), NaN when not triangulated
 * @param faceSizeDistanceM the eye's distance from the screen centre as the face's size alone puts it (the first
 *                         camera's sighting, uncalibrated), NaN when unseen: what one camera would have said
 * @param visitors         how many visitors were seen at this moment (the owner among them)
 * @param owner            the owner's visitor number (stable while they own the view), -1 without one
 * @param detectionMillis  the slowest camera's detection time for the frames fused
 */
public record FusedEvent(int frameIndex, long timestampNanos, boolean detected, TrackState state, Vec eye, Vec rawEye,
                         List<Integer> cameras, boolean triangulated, double residualM, double faceSizeDistanceM,
                         int visitors, int owner, double detectionMillis) implements HeadEvent {
    public FusedEvent {
        cameras = List.copyOf(cameras);
    }

    /** Before any frame: the eye at rest. */
    public static FusedEvent idle() {
        return new FusedEvent(-1, 0, false, TrackState.CENTRED, VisitorFusion.REST, null, List.of(), false, Double.NaN, Double.NaN, 0, -1, 0);
    }

    public double seconds() { return timestampNanos / 1e9; }

    /** The eye's distance from the screen centre, metres. */
    public double distanceM() { return eye.length(); }

    /** The eye in the coordinates of a centred window {@code width} metres wide and {@code aspect} (height / width) as high. */
    public WindowEye.Point inWindow(double widthM, double aspect) {
        Vec[] c = WindowEye.centredWindow(widthM, widthM * aspect);
        return WindowEye.inWindow(eye, c[0], c[1], c[2]);
    }
}
