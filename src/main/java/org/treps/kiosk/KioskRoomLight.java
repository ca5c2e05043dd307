package org.treps.kiosk;

import java.util.Locale;
import org.treps.model.RoomLight;
import org.treps.render.viewer.CanvasViewer;
import org.treps.track.EyeTracker;
import org.treps.track.roomlight.RoomLightMeter;

/**
 * The room's light into a viewer (docs/room-light.md): the head tracker's frames (its first camera's, of several) are measured by a
 * {@link RoomLightMeter} on its thread while the viewer's room light is on, and each estimate goes to the viewer.
 * Here because render and track must not know each other.
 */
public final class KioskRoomLight {
    private KioskRoomLight() {}

    /** Joins {@code tracker}'s frames to {@code viewer}'s room light, and turns it on when {@code on}; returns the meter. */
    public static RoomLightMeter attach(CanvasViewer viewer, EyeTracker<?> tracker, boolean on) {
        RoomLightMeter meter = new RoomLightMeter(tracker::settings, () -> viewer.roomLight().on());
        meter.addListener(viewer.roomLight()::show);
        tracker.addFrameListener(meter);
        viewer.roomLight().attach();
        viewer.roomLight().setOn(on);
        return meter;
    }

    /**
     * As above, and the kiosk's log says what the room light found whenever the number of lamps changes (at most
     * once a minute): whoever installs the kiosk reads there whether the camera sees the lamps it should.
     */
    public static RoomLightMeter attach(CanvasViewer viewer, EyeTracker<?> tracker, boolean on, KioskLog log) {
        RoomLightMeter meter = attach(viewer, tracker, on);
        int[] lamps = {-1};
        meter.addListener(e -> {   // the tracker's thread, one listener: no other reader of lamps
            if (e.lamps().size() == lamps[0]) return;
            lamps[0] = e.lamps().size();
            log.infoAtMostEvery("room light", 60, describe(e));
        });
        return meter;
    }

    /** "room light: 3 lamps, the strongest from the painting's right and above (0.28, 0.19, 0.94), linear colour 1.00, 0.62, 0.32". */
    static String describe(RoomLight e) {
        if (e.lamps().isEmpty()) return String.format(Locale.ROOT, "room light: no lamp in view, ambient %.3f", e.ambientLuminance());
        RoomLight.Lamp l = e.lamps().get(0);
        String side = l.x() > 0.1 ? "right" : l.x() < -0.1 ? "left" : "front";
        String height = l.y() > 0.1 ? " and above" : l.y() < -0.1 ? " and below" : "";
        return String.format(Locale.ROOT, "room light: %d lamp%s, the strongest from the painting's %s%s (%.2f, %.2f, %.2f), linear colour %.2f, %.2f, %.2f",
                e.lamps().size(), e.lamps().size() == 1 ? "" : "s", side, height, l.x(), l.y(), l.z(), l.red(), l.green(), l.blue());
    }
}
