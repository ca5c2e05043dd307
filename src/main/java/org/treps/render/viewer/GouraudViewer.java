package org.treps.render.viewer;

import org.jogamp.java3d.Appearance;
import org.jogamp.java3d.Canvas3D;
import org.jogamp.java3d.PolygonAttributes;
import org.jogamp.java3d.TextureAttributes;
import org.jogamp.java3d.TextureUnitState;
import org.jogamp.vecmath.Color4f;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.GouraudLightMap;
import org.treps.render.Lighting;

/**
 * The seed's smooth shader on texture combiners: unit 0 DOT3 of the normal texture with the light map (a uniform
 * colour, so it is the unit's constant colour rather than a texture), unit 1 modulates by the colour texture,
 * unit 2 by the light colour. The same set-up as the OSMesa host's Dot3Combiners.
 */
final class GouraudViewer extends CanvasViewer {
    private TextureAttributes lightMap, lightColour;
    private double bump = 1.0;

    GouraudViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting) {
        super(canvas, colour, normals, lighting);
    }

    @Override public org.treps.render.Shading shading() { return org.treps.render.Shading.GOURAUD; }

    @Override protected Appearance createAppearance(Lighting initial) {
        bump = initial.bumpStrength();

        lightMap = combine(TextureAttributes.COMBINE_DOT3, TextureAttributes.COMBINE_TEXTURE_COLOR, TextureAttributes.COMBINE_CONSTANT_COLOR);
        TextureAttributes modulate = combine(TextureAttributes.COMBINE_MODULATE, TextureAttributes.COMBINE_TEXTURE_COLOR,
                TextureAttributes.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE);
        lightColour = combine(TextureAttributes.COMBINE_MODULATE, TextureAttributes.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
                TextureAttributes.COMBINE_CONSTANT_COLOR);
        setColours(initial);

        Appearance appearance = new Appearance();
        appearance.setTextureUnitState(new TextureUnitState[] {
                textureUnit(() -> CanvasTextures3D.normals(normals(), bump), lightMap, TextureUnits.Reads.NORMALS, (t, step) -> CanvasTextures3D.refillNormals(t, normals(), bump, step)),
                textureUnit(() -> CanvasTextures3D.colour(colour()), modulate, TextureUnits.Reads.COLOUR, null),
                textureUnit(() -> CanvasTextures3D.colour(colour()), lightColour, TextureUnits.Reads.FIXED, null),   // any texture enables the unit; only its constant is read
        });
        PolygonAttributes twoSided = new PolygonAttributes();
        twoSided.setCullFace(PolygonAttributes.CULL_NONE);
        appearance.setPolygonAttributes(twoSided);
        return appearance;
    }

    private static TextureAttributes combine(int mode, int source0, int source1) {
        TextureAttributes t = new TextureAttributes();
        t.setTextureMode(TextureAttributes.COMBINE);
        t.setCombineRgbMode(mode);
        t.setCombineRgbSource(0, source0);
        t.setCombineRgbSource(1, source1);
        t.setCombineRgbFunction(0, TextureAttributes.COMBINE_SRC_COLOR);
        t.setCombineRgbFunction(1, TextureAttributes.COMBINE_SRC_COLOR);
        t.setCombineRgbScale(1);
        t.setCombineAlphaMode(TextureAttributes.COMBINE_REPLACE);
        t.setCombineAlphaSource(0, TextureAttributes.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE);
        t.setCapability(TextureAttributes.ALLOW_BLEND_COLOR_WRITE);
        return t;
    }

    @Override protected void applyLighting(Lighting l) {
        setColours(l);
        if (l.bumpStrength() != bump) {
            bump = l.bumpStrength();
            renewTexture(unitAt(0));
        }
    }

    private void setColours(Lighting l) {
        lightMap.setTextureBlendColor(colour4(GouraudLightMap.colour(l, space)));
        lightColour.setTextureBlendColor(colour4(l.light().rgb()));
    }

    private static Color4f colour4(int rgb) {
        return new Color4f((rgb >> 16 & 0xff) / 255f, (rgb >> 8 & 0xff) / 255f, (rgb & 0xff) / 255f, 1f);
    }
}
