package org.treps.kiosk;

import java.util.Locale;
import java.util.function.Consumer;
import org.treps.model.RoomLight;
import org.treps.render.viewer.CanvasViewer;
import org.treps.track.EyeTracker;
import org.treps.track.FusedTracker;
import org.treps.track.roomlight.RigRoomLightMeter;
import org.treps.track.roomlight.RoomLightMeter;

/**
 * The room's light into a viewer (docs/room-light.md): the head tracker's frames (every camera's, of a rig) are measured by a
 * {@link RoomLightMeter} ({@link RigRoomLightMeter}) on the tracker's thread(s) while the viewer's room light is on, and each
 * estimate goes to the viewer.
 * Here because render and track must not know each other.
 */
public final class KioskRoomLight {
    private KioskRoomLight() {}

    /**
     * Joins {@code tracker}'s frames to {@code viewer}'s room light, and turns it on when {@code on}; returns where the
     * estimates are heard. A rig's every camera is measured at its own pose and their lamps merged
     * ({@link RigRoomLightMeter}); one camera's frames go to a {@link RoomLightMeter} as before.
     */
    public static Consumer<Consumer<RoomLight>> attach(CanvasViewer viewer, EyeTracker<?> tracker, boolean on) {
        Consumer<Consumer<RoomLight>> estimates;
        if (tracker instanceof FusedTracker fused) {
            RigRoomLightMeter meter = new RigRoomLightMeter(fused.rig(), () -> viewer.roomLight().on());
            fused.addCameraFrameListener(meter);
            estimates = meter::addListener;
        } else {
            RoomLightMeter meter = new RoomLightMeter(tracker::settings, () -> viewer.roomLight().on());
            tracker.addFrameListener(meter);
            estimates = meter::addListener;
        }
        estimates.accept(viewer.roomLight()::show);
        viewer.roomLight().attach();
        viewer.roomLight().setOn(on);
        return estimates;
    }

    /**
     * As above, and the kiosk's log says what the room light found whenever the number of lamps changes (at most
     * once a minute): whoever installs the kiosk reads there whether the camera sees the lamps it should.
     */
    public static Consumer<Consumer<RoomLight>> attach(CanvasViewer viewer, EyeTracker<?> tracker, boolean on, KioskLog log) {
        Consumer<Consumer<RoomLight>> estimates = attach(viewer, tracker, on);
        int[] lamps = {-1};
        estimates.accept(e -> {   // a tracker thread, one estimate at a time, one listener: no other reader of lamps
            if (e.lamps().size() == lamps[0]) return;
            lamps[0] = e.lamps().size();
            log.infoAtMostEvery("room light", 60, describe(e));
        });
        return estimates;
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
