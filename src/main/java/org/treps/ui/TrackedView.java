package org.treps.ui;

import java.util.Objects;
import java.util.function.Function;
import org.treps.model.CameraSettings;
import org.treps.render.viewer.HeadCoupling;
import org.treps.render.viewer.ViewerOffset;
import org.treps.track.EyeTracker;
import org.treps.track.HeadEvent;
import org.treps.track.TrackingEvent;
import org.treps.track.FusedEvent;
import org.treps.track.WindowEye;

/**
 * From a tracker's event to what a viewer takes, for the two head couplings (here because it needs both track and
 * render, which must not know each other; the CLI's kiosk and the GUI's use it alike). Pure.
 */
public final class TrackedView {
    private TrackedView() {}

    /**
     * A true window: the eye's position and distance ({@link WindowEye}) in a full-screen window {@code aspect}
     * (height / width) times as high as the settings' screen width, as -1..1 of the window's half-width and
     * half-height (y down) and z in window widths. The centre until the tracker has a distance.
     */
    public static ViewerOffset window(TrackingEvent e, CameraSettings s, double aspect) {
        if (!(aspect > 0)) return ViewerOffset.CENTRE;   // a window not laid out yet
        WindowEye.Point p = WindowEye.of(e, s, aspect);
        if (p == null || !(p.z() > 0)) return ViewerOffset.CENTRE;
        return new ViewerOffset(2 * p.x() - 1, 2 * p.y() / aspect - 1, p.z());
    }

    /**
     * A true window from several cameras' fused eye (already in metres in the screen frame): as {@link #window(TrackingEvent,
     * CameraSettings, double)}, for a window {@code widthM} wide and {@code aspect} times as high; a
     * fused eye always has a distance (it rests at {@code VisitorFusion.REST} without a visitor).
     */
    public static ViewerOffset window(FusedEvent e, double widthM, double aspect) {
        if (!(aspect > 0)) return ViewerOffset.CENTRE;
        WindowEye.Point p = e.inWindow(widthM, aspect);
        if (!(p.z() > 0)) return ViewerOffset.CENTRE;
        return new ViewerOffset(2 * p.x() - 1, 2 * p.y() / aspect - 1, p.z());
    }

    /**
     * A true window from either tracker's event: one camera's through the settings' geometry, several cameras' fused
     * eye in a window as wide as the settings' screen.
     */
    public static ViewerOffset window(HeadEvent e, CameraSettings s, double aspect) {
        if (e instanceof FusedEvent f) return window(f, s.screenWidthM(), aspect);
        return window((TrackingEvent) e, s, aspect);
    }

    /**
     * The seed's tilt with the settings' painting rotation: the canvas turns by rotation x (y) degrees at viewer
     * x (y) = ±1, under a coupling whose largest tilt is {@link #tiltCoupling}'s.
     */
    public static ViewerOffset tilt(TrackingEvent e, CameraSettings s) {
        double max = Math.max(s.rotationX(), s.rotationY());
        return max == 0 ? ViewerOffset.CENTRE : new ViewerOffset(e.viewerX() * s.rotationX() / max, -e.viewerY() * s.rotationY() / max);
    }

    /** The tilt coupling the settings' rotation asks for. */
    public static HeadCoupling tiltCoupling(CameraSettings s) {
        return new HeadCoupling(Math.max(s.rotationX(), s.rotationY()), false);
    }

    /**
     * The viewer's offset source on {@code tracker} through {@code mapping} ({@link #window} or {@link #tilt}) that
     * tells the viewer of each event whose offset differs from the last one told, on the tracker's thread, so the
     * viewer draws each head movement as it is detected instead of free-running and polling (the kiosk's path).
     */
    public static <E extends HeadEvent> ViewerOffset.Notifying follow(EyeTracker<E> tracker, Function<? super E, ViewerOffset> mapping) {
        return new Following<>(tracker, mapping);
    }

    private static final class Following<E extends HeadEvent> implements ViewerOffset.Notifying {
        private final EyeTracker<E> tracker;
        private final Function<? super E, ViewerOffset> mapping;
        private volatile Runnable changed = () -> {};
        private ViewerOffset told;   // only the tracker thread touches it

        Following(EyeTracker<E> tracker, Function<? super E, ViewerOffset> mapping) {
            this.tracker = tracker;
            this.mapping = Objects.requireNonNull(mapping);
            tracker.addListener(e -> {
                ViewerOffset o = mapping.apply(e);
                if (o.equals(told)) return;   // a visitor standing still, or nobody there: nothing new to draw
                told = o;
                changed.run();
            });
        }

        @Override public ViewerOffset current() { return mapping.apply(tracker.latest()); }

        @Override public void whenChanged(Runnable r) { changed = Objects.requireNonNull(r); }
    }

    /** The window coupling (the largest tilt is unused off-axis). */
    public static final HeadCoupling WINDOW = new HeadCoupling(HeadCoupling.DEFAULT.maxAngleDegrees(), true);
}
