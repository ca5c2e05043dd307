package org.treps.render;

import java.util.ArrayList;
import java.util.List;
import org.treps.model.RoomLight;

/**
 * The room's light as the painting's lights (docs/room-light.md): the estimated lamps become directional lights, the
 * strongest first, in as many slots as the lighting has (a compiled shader's light count is fixed; spare slots stay
 * black), and the ambient sets k_a. The screen frame the estimate is in has the canvas's axes (x right, y up, z out
 * into the room), so a lamp's direction is a {@link Light#towards} direction as it is.
 */
public final class RoomLighting {
    /** Bounds of k_a: a canvas with no ambient is black in its shadows; more than this and the relief flattens out. */
    static final double MIN_AMBIENT = 0.05, MAX_AMBIENT = 0.5;
    /** Two lightings closer than this in every colour channel, direction component and k_a look the same. */
    static final double SAME = 0.002;

    private RoomLighting() {}

    /** {@code user} with its lights and ambient taken from {@code room}; its material, mode, viewer and coat kept. */
    public static Lighting lit(Lighting user, RoomLight room) {
        int slots = user.lights().size();
        List<Light> lights = new ArrayList<>(slots);
        double strongest = room.lamps().isEmpty() ? 0 : room.lamps().get(0).strength();
        // lamp strengths relative to the strongest: it shines as bright as a white light the user would set
        for (RoomLight.Lamp l : room.lamps()) {
            if (lights.size() == slots || !(strongest > 0)) break;
            double k = l.strength() / strongest;
            lights.add(new Light(l.x(), l.y(), l.z(), l.red() * k, l.green() * k, l.blue() * k, true));
        }
        double ambient;
        if (lights.isEmpty()) {
            ambient = Math.min(1, user.ambient() + user.diffuse());   // no lamp: the room lights the canvas evenly
        } else {
            // the ambient's share of the light on a canvas facing the room: pi A against the lamps' luminance x solid angle;
            // a saturated lamp's strength is a lower bound, so the share over-reads, hence the upper bound
            double pa = Math.PI * room.ambientLuminance(), lamps = room.lamps().stream().mapToDouble(RoomLight.Lamp::strength).sum();
            ambient = Math.max(MIN_AMBIENT, Math.min(MAX_AMBIENT, pa / (pa + lamps)));
        }
        while (lights.size() < slots) lights.add(new Light(0, 0, 1, 0, 0, 0, true));
        return user.withLights(lights).withMaterial(ambient, user.diffuse(), user.specular(), user.shininess());
    }

    /**
     * {@code l} with black directional lights added up to {@code slots}: a viewer's shader is compiled for the light
     * count it starts with, so a viewer that will show the room's four lamps must start with four.
     */
    public static Lighting withSlots(Lighting l, int slots) {
        if (l.lights().size() >= slots) return l;
        List<Light> lights = new ArrayList<>(l.lights());
        while (lights.size() < slots) lights.add(new Light(0, 0, 1, 0, 0, 0, true));
        return l.withLights(lights);
    }

    /** Whether {@code a} and {@code b} would look the same: a smoothed estimate creeps, and each change costs a frame. */
    public static boolean same(Lighting a, Lighting b) {
        if (a.lights().size() != b.lights().size() || Math.abs(a.ambient() - b.ambient()) > SAME) return false;
        // all else (material, mode, coat, eye) must be equal: a with b's lights and k_a is then b
        if (!a.withLights(b.lights()).withMaterial(b.ambient(), a.diffuse(), a.specular(), a.shininess()).equals(b)) return false;
        for (int i = 0; i < a.lights().size(); i++) {
            Light p = a.lights().get(i), q = b.lights().get(i);
            if (p.directional() != q.directional()) return false;
            double[] d = {p.x() - q.x(), p.y() - q.y(), p.z() - q.z(), p.red() - q.red(), p.green() - q.green(), p.blue() - q.blue()};
            for (double v : d) if (Math.abs(v) > SAME) return false;
        }
        return true;
    }
}
