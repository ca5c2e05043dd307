package org.treps.kiosk;

import org.treps.render.viewer.CanvasViewer;
import org.treps.track.HeadTracker;
import org.treps.track.roomlight.RoomLightMeter;

/**
 * The room's light into a viewer (docs/room-light.md): the head tracker's frames are measured by a
 * {@link RoomLightMeter} on its thread while the viewer's room light is on, and each estimate goes to the viewer.
 * Here because render and track must not know each other.
 */
public final class KioskRoomLight {
    private KioskRoomLight() {}

    /** Joins {@code tracker}'s frames to {@code viewer}'s room light, and turns it on when {@code on}; returns the meter. */
    public static RoomLightMeter attach(CanvasViewer viewer, HeadTracker tracker, boolean on) {
        RoomLightMeter meter = new RoomLightMeter(tracker::settings, () -> viewer.roomLight().on());
        meter.addListener(viewer.roomLight()::show);
        tracker.addFrameListener(meter);
        viewer.roomLight().attach();
        viewer.roomLight().setOn(on);
        return meter;
    }
}
