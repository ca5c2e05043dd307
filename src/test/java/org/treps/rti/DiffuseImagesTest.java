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
