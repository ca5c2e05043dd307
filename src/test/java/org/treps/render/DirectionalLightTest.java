package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;

/** Directional lights (RTI's lights at infinity): y up the canvas, normalised, never attenuated. */
class DirectionalLightTest {
    @Test void theDirectionIsNormalisedAndKeepsItsKind() {
        Light l = Light.towards(0, 3, 4);
        assertThat(l.directional()).isTrue();
        assertThat(l.y()).isCloseTo(0.6, within(1e-12));
        assertThat(l.z()).isCloseTo(0.8, within(1e-12));
        assertThat(l.at(1, 0, 0).directional()).isTrue();
        assertThat(l.withColour(1, 0, 0).directional()).isTrue();
        assertThat(Light.white(0.5, 0.5, 1).directional()).isFalse();
        assertThatThrownBy(() -> Light.towards(0, 0, 0)).hasMessageContaining("0,0,0");
    }

    @Test void aFlatCanvasUnderADirectionalLightIsUniformUnlikeUnderAPointLight() {
        RgbaImage grey = TestSurfaces.uniform(30, 20, 0xc0c0c0);
        Lighting base = Lighting.defaults().withMaterial(0, 1, 0, 10).withAttenuationRadius(0.8);
        RgbaImage directional = ReferenceRenderer.render(grey, NormalMap.flat(30, 20), Shading.PHONG, base.withLight(Light.towards(0.5, 0.5, 0.7)));
        assertThat(directional.pixels()).containsOnly(directional.argb(0, 0));
        // the flat normal as the 8-bit texture holds it: x and y are byte 128, a hair above 0
        double d = NormalTexture.fromByte((byte) 128), len = Math.sqrt(2 * d * d + 1);
        double nl = (d * 0.5 + d * 0.5 + 0.7) / len / Math.sqrt(0.25 + 0.25 + 0.49);
        assertThat(directional.argb(0, 0) & 0xff).isEqualTo((int) Math.round(0xc0 / 255.0 * nl * 255));   // no attenuation despite the radius
        RgbaImage point = ReferenceRenderer.render(grey, NormalMap.flat(30, 20), Shading.PHONG, base.withLight(Light.white(0.5, 0.5, 0.7)));
        assertThat(point.argb(0, 0)).isNotEqualTo(point.argb(15, 10));
    }

    @Test void yPointsUpTheCanvas() {
        // a bump lit from the canvas top (+y of the direction) is brighter on its upper flank
        NormalMap bump = TestSurfaces.bump(40, 40, 12, 6);
        RgbaImage out = ReferenceRenderer.render(TestSurfaces.uniform(40, 40, 0xc0c0c0), bump, Shading.PHONG,
                Lighting.defaults().withMaterial(0, 1, 0, 10).withLight(Light.towards(0, 1, 0.6)));
        assertThat(ImageComparison.meanBrightness(out, 14, 10, 26, 17)).isGreaterThan(ImageComparison.meanBrightness(out, 14, 23, 26, 30) + 20);
    }

    @Test void theGouraudLightMapEncodesTheDirectionItself() {
        CanvasSpace space = CanvasSpace.of(100, 50);
        int rgb = GouraudLightMap.colour(Lighting.defaults().withLight(Light.towards(0, 0, 1)), space);
        assertThat(rgb).isEqualTo(0x80 << 16 | 0x80 << 8 | 0xff);
    }
}
