package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/** The specialised diffuse renderer against the general CPU reference: the same pixels, bit for bit. */
class DiffuseImagesTest {
    @Test void equalsTheReferenceRendererForEveryDomeLight() {
        RtiSurfaces.Surface s = RtiSurfaces.random(37, 23, 2010);
        DiffuseImages fast = new DiffuseImages(s.colour(), s.normals());
        for (Light l : LightDome.lights(12)) {
            RgbaImage reference = RtiExport.exact(s.colour(), s.normals(), l);
            assertThat(fast.image(l).pixels()).as("light %s", l).isEqualTo(reference.pixels());
        }
    }

    @Test void equalsTheReferenceRendererInLinearLight() {
        RtiSurfaces.Surface s = RtiSurfaces.random(37, 23, 2011);
        DiffuseImages fast = new DiffuseImages(s.colour(), s.normals(), true);
        DiffuseImages asStored = new DiffuseImages(s.colour(), s.normals());
        for (Light l : LightDome.lights(12)) {
            RgbaImage reference = RtiExport.exact(s.colour(), s.normals(), l, true);
            assertThat(fast.image(l).pixels()).as("light %s", l).isEqualTo(reference.pixels());
            assertThat(reference.pixels()).as("the switch reaches the reference").isNotEqualTo(asStored.image(l).pixels());
        }
    }

    /** sRGB of (n·l = 0.5) times the linear level of 128 (0.2158): 0.1079 linear encodes to level 92 (not 64, the product as stored). */
    @Test void aHalfLitMidGreyInLinearLightIsBrighterThanLitAsStored() {
        RgbaImage grey = RtiSurfaces.uniform(2, 2, 0x808080);
        Light sixty = Light.towards(Math.sqrt(0.75), 0, 0.5);   // 60 degrees off the flat normal: n.l = 0.5
        assertThat(new DiffuseImages(grey, org.treps.model.NormalMap.flat(2, 2), true).image(sixty).argb(0, 0) & 0xff).isBetween(92, 93);
        assertThat(new DiffuseImages(grey, org.treps.model.NormalMap.flat(2, 2)).image(sixty).argb(0, 0) & 0xff).isEqualTo(64);
    }

    @Test void aLightBelowTheHorizonLeavesAFlatCanvasBlack() {
        RtiSurfaces.Surface s = RtiSurfaces.dome(16, 16, 100);
        RgbaImage img = new DiffuseImages(s.colour(), s.normals()).image(Light.towards(0.3, 0.2, -0.5));
        assertThat(img.argb(0, 0)).isEqualTo(0xff000000);
    }

    @Test void aLightStraightAboveShowsAFlatCanvasAtItsColour() {
        RgbaImage colour = RtiSurfaces.uniform(4, 3, 0x336699);
        RgbaImage img = new DiffuseImages(colour, org.treps.model.NormalMap.flat(4, 3)).image(Light.towards(0, 0, 2));
        // the flat normal decodes from byte 255 to exactly 1, so n.l = 1
        assertThat(img.pixels()).containsOnly(0xff336699);
    }
}
