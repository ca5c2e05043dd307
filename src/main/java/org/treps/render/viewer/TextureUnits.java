package org.treps.render.viewer;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.jogamp.java3d.Appearance;
import org.jogamp.java3d.Texture2D;
import org.jogamp.java3d.TextureAttributes;
import org.jogamp.java3d.TextureUnitState;

/**
 * A viewer's texture units, each with the maker of its texture and what that texture is made from, so that new maps
 * ({@link CanvasViewer#setMaps}) remake only the textures of the maps that changed, or refill them in place. Used
 * under the viewer's lock.
 */
final class TextureUnits {
    /** What a unit's texture is made from. */
    enum Reads { COLOUR, NORMALS, FIXED }

    /**
     * Writes the viewer's current normals into {@code t} in place, one normal in {@code step} x {@code step}; false
     * when it cannot. A live build hands new normals several times a second, and a new 1024x768 Texture2D each time
     * cost more than the rest of the frame.
     */
    @FunctionalInterface interface Refill {
        boolean refill(Texture2D t, int step);
    }

    private record Unit(TextureUnitState state, Supplier<Texture2D> make, Reads reads, Refill refill) {
        Unit with(TextureUnitState fresh) { return new Unit(fresh, make, reads, refill); }
    }

    private final List<Unit> units = new ArrayList<>();

    /** A unit whose texture {@code make} builds from {@code reads}; {@code refill} may be null (then it is remade). */
    TextureUnitState add(Supplier<Texture2D> make, TextureAttributes attributes, Reads reads, Refill refill) {
        TextureUnitState unit = new TextureUnitState(make.get(), attributes, null);
        unit.setCapability(TextureUnitState.ALLOW_STATE_READ);
        units.add(new Unit(unit, make, reads, refill));
        return unit;
    }

    /** Swaps {@code unit} in {@code appearance} for one with a freshly made texture; returns the new unit. */
    TextureUnitState renew(TextureUnitState unit, Appearance appearance) {
        for (int i = 0; i < units.size(); i++) {
            Unit u = units.get(i);
            if (u.state() != unit) continue;
            TextureUnitState fresh = new TextureUnitState(u.make().get(), unit.getTextureAttributes(), null);
            fresh.setCapability(TextureUnitState.ALLOW_STATE_READ);
            TextureUnitState[] all = appearance.getTextureUnitState();
            for (int slot = 0; slot < all.length; slot++)
                if (all[slot] == unit) appearance.setTextureUnitState(slot, fresh);
            units.set(i, u.with(fresh));
            return fresh;
        }
        throw new IllegalArgumentException("not a unit of this viewer");
    }

    /** The viewer's maps changed as said: refills or remakes the textures made from them, normals at {@code step}. */
    void mapsChanged(Appearance appearance, boolean colourChanged, boolean normalsChanged, int step) {
        for (Unit u : List.copyOf(units)) {
            if (u.reads() == Reads.FIXED || u.reads() == Reads.COLOUR && !colourChanged || u.reads() == Reads.NORMALS && !normalsChanged) continue;
            if (u.reads() == Reads.NORMALS && u.refill() != null && u.refill().refill((Texture2D) u.state().getTexture(), step)) continue;
            renew(u.state(), appearance);
        }
    }
}
