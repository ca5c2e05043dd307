package org.treps.render.viewer;

import java.util.Arrays;
import java.util.function.Supplier;
import org.jogamp.java3d.Appearance;
import org.jogamp.java3d.GeometryArray;
import org.jogamp.java3d.QuadArray;
import org.jogamp.java3d.Shape3D;
import org.jogamp.java3d.Texture2D;
import org.jogamp.java3d.TextureAttributes;
import org.jogamp.java3d.TextureUnitState;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

/**
 * The painting's quad in a viewer's scene: its shape, the appearance it shows, the texture units in that appearance
 * and the maps their textures are made from. New maps ({@link CanvasViewer#setMaps}) remake or refill only the
 * textures of the maps that changed, and a new appearance keeps the units in use. The viewer calls it under its own
 * lock, except while it builds the scene.
 */
final class CanvasQuad {
    /** The maps shown; the texture suppliers read them when they run, on whichever thread remakes a texture. */
    private volatile RgbaImage colour;
    private volatile NormalMap normals;
    /** The step the normal textures were last refilled at: 1 is full resolution ({@link CanvasViewer#showGrowing}). */
    private int normalsStep = 1;
    private final TextureUnits units = new TextureUnits();
    private Appearance appearance;
    private Shape3D shape;

    CanvasQuad(RgbaImage colour, NormalMap normals) {
        if (!normals.sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("colour is " + colour.width() + "x" + colour.height() + " but normals are "
                    + normals.width() + "x" + normals.height());
        this.colour = colour;
        this.normals = normals;
    }

    RgbaImage colour() { return colour; }

    NormalMap normals() { return normals; }

    /** The quad's shape, showing {@code first}; made once, while the scene is built. */
    Shape3D shape(double aspect, Appearance first) {
        appearance = first;
        allowUnitSwaps(first);
        shape = new Shape3D(geometry(aspect), first);
        shape.setCapability(Shape3D.ALLOW_APPEARANCE_WRITE);
        return shape;
    }

    /** Four corners with texture coordinates (0,0) at the painting's top-left, one set shared by every unit. */
    private static QuadArray geometry(double aspect) {
        double w = CanvasViewer.HALF_WIDTH, a = aspect * w;
        QuadArray q = new QuadArray(4, GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_2, 1, new int[] {0, 0, 0, 0});
        q.setCoordinates(0, new double[] {-w, a, 0, -w, -a, 0, w, -a, 0, w, a, 0});
        q.setTextureCoordinates(0, 0, new float[] {0, 0, 0, 1, 1, 1, 1, 0});
        return q;
    }

    /** Shows new maps of the shown size, their normals at {@code step} (see {@link CanvasViewer#showGrowing}). */
    void setMaps(RgbaImage newColour, NormalMap newNormals, int step) {
        if (newColour.width() != colour.width() || newColour.height() != colour.height() || !newNormals.sameSize(colour.width(), colour.height()))
            throw new IllegalArgumentException("the viewer shows " + colour.width() + "x" + colour.height() + "; got a colour image "
                    + newColour.width() + "x" + newColour.height() + " and normals " + newNormals.width() + "x" + newNormals.height());
        boolean colourChanged = newColour.pixels() != colour.pixels() && !Arrays.equals(newColour.pixels(), colour.pixels());
        boolean normalsChanged = newNormals != normals || step != normalsStep;
        normalsStep = step;
        colour = newColour;
        normals = newNormals;
        units.mapsChanged(appearance, colourChanged, normalsChanged, step);
    }

    private static void allowUnitSwaps(Appearance a) {
        if (a.isLive() || a.isCompiled()) return;   // an appearance shown before has them already
        a.setCapability(Appearance.ALLOW_TEXTURE_UNIT_STATE_READ);
        a.setCapability(Appearance.ALLOW_TEXTURE_UNIT_STATE_WRITE);
    }

    /** Shows {@code next} (built without textures) on the quad with the units in use, in one scene-graph change. */
    void replaceAppearance(Appearance next) {
        if (next == appearance) return;
        allowUnitSwaps(next);
        next.setTextureUnitState(appearance.getTextureUnitState());
        shape.setAppearance(next);
        appearance = next;
    }

    TextureUnitState unitAt(int slot) { return appearance.getTextureUnitState(slot); }

    /** See {@link CanvasViewer#textureUnit}. */
    TextureUnitState textureUnit(Supplier<Texture2D> make, TextureAttributes attributes, TextureUnits.Reads reads, TextureUnits.Refill refill) {
        return units.add(make, attributes, reads, refill);
    }

    /** See {@link CanvasViewer#renewTexture}. */
    TextureUnitState renewTexture(TextureUnitState unit) { return units.renew(unit, appearance); }
}
