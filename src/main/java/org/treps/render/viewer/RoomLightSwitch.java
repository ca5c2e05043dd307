package org.treps.render.viewer;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.treps.model.RoomLight;
import org.treps.render.Lighting;
import org.treps.render.RoomLighting;

/**
 * A viewer's room light (docs/room-light.md): whether the room's estimated light drives the viewer's lights (the
 * {@code L} key, View ▸ Room light, {@code kiosk --room-light on}), and the newest estimate, which whoever measures
 * the room hands in on any thread. Off, or with no estimate yet, the user's own lights show.
 */
public final class RoomLightSwitch {
    private final Runnable changed;
    private final List<Consumer<Boolean>> listeners = new CopyOnWriteArrayList<>();
    private volatile boolean on, attached;
    private volatile RoomLight estimate;

    RoomLightSwitch(Runnable changed) { this.changed = changed; }

    /** Says that something measures the room for this viewer (a camera or replay); without it the key has nothing to show. */
    public void attach() { attached = true; }

    public boolean attached() { return attached; }

    public boolean on() { return on; }

    /** Turns it on or off; the lights change at once, and the listeners hear it on the caller's thread. */
    public void setOn(boolean value) {
        if (on == value) return;
        on = value;
        changed.run();
        for (Consumer<Boolean> l : listeners) l.accept(value);
    }

    /** {@code l} hears each on or off from now on (a menu's check mark follows the key). */
    public void addListener(Consumer<Boolean> l) { listeners.add(l); }

    /** The newest estimate, or null: none yet, or the camera went (the user's lights, or the kiosk's sweep, show then). */
    public void show(RoomLight e) {
        estimate = e;
        if (on) changed.run();
    }

    public RoomLight estimate() { return estimate; }

    /** What the viewer shows for the user's {@code l}: the room's light while on and estimated, else {@code l}. */
    Lighting lit(Lighting l) {
        RoomLight e = estimate;
        return on && e != null ? RoomLighting.lit(l, e) : l;
    }
}
