package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.ReferenceRenderer;

/** The CPU reference against hand-worked values of its own equations. */
class ReferenceRendererTest {
    private static final int GREY = 0x808080;
    private static final double C = 128 / 255.0;

    /** One pixel, flat, with the light and the viewer straight above it: n.l = r.v = n.h = v.h = 1. */
    private static double onePixel(Shading shading, Lighting lighting) {
        RgbaImage out = ReferenceRenderer.render(TestSurfaces.uniform(1, 1, GREY), NormalMap.flat(1, 1), shading, lighting);
        return (out.argb(0, 0) >> 8 & 0xff);
    }

    private static Lighting overhead() {
        return Lighting.defaults().withLight(Light.white(0.5, 0.5, 1)).withViewer(0.5, 0.5, 3).withMaterial(0.1, 0.6, 0.3, 20);
    }

    @Test void flatShowsTheColourUnlit() {
        RgbaImage colour = TestSurfaces.painting(13, 7, 1);
        RgbaImage out = ReferenceRenderer.render(colour, TestSurfaces.bumpy(13, 7, 2), Shading.FLAT, Lighting.defaults());
        assertThat(out).isEqualTo(colour);
    }

    @Test void phongHeadOnIsAmbientPlusDiffusePlusFullSpecular() {
        assertThat(onePixel(Shading.PHONG, overhead())).isEqualTo(Math.round(((0.1 + 0.6) * C + 0.3) * 255));
    }

    @Test void blinnPhongHeadOnMatchesPhong() {
        assertThat(onePixel(Shading.BLINN_PHONG, overhead())).isEqualTo(onePixel(Shading.PHONG, overhead()));
    }

    @Test void cookTorranceHeadOnIsFresnelOverRoughnessSquared() {
        Lighting l = overhead().withMicrofacets(0.5, 0.1);
        // D = 1/m^2, F = F0, G = 1, n.v = n.l = 1
        assertThat(onePixel(Shading.COOK_TORRANCE, l)).isEqualTo(Math.round(((0.1 + 0.6) * C + 0.3 * 0.1 / 0.25) * 255));
    }

    @Test void attenuationHalvesTheLightAtHalfTheRadius() {
        Lighting l = overhead().withSpecular(0).withAttenuationRadius(2);
        assertThat(onePixel(Shading.PHONG, l)).isEqualTo(Math.round((0.1 + 0.6 * 0.5) * C * 255));
    }

    @Test void twoLightsAddUp() {
        Lighting one = overhead().withMaterial(0, 0.3, 0, 20);
        Lighting two = one.withLights(List.of(Light.white(0.5, 0.5, 1), Light.white(0.5, 0.5, 1)));
        assertThat(onePixel(Shading.PHONG, two)).isEqualTo(Math.round(2 * 0.3 * C * 255));
        assertThat(onePixel(Shading.PHONG, one)).isEqualTo(Math.round(0.3 * C * 255));
    }

    @Test void gouraudWithTheLightOverheadKeepsTheColour() {
        RgbaImage colour = TestSurfaces.painting(9, 5, 3);
        RgbaImage out = ReferenceRenderer.render(colour, NormalMap.flat(9, 5), Shading.GOURAUD,
                Lighting.defaults().withLight(Light.white(0.5, 0.5, 1)));
        assertThat(out).isEqualTo(colour);
    }

    @Test void gouraudIsTheCosineOfTheLightAngle() {
        // light 45 degrees to the right of the centre: n.l = cos 45
        Lighting l = Lighting.defaults().withLight(Light.white(1.5, 0.5, 1));
        double out = onePixel(Shading.GOURAUD, l);
        assertThat(out).isCloseTo(C * Math.cos(Math.PI / 4) * 255, org.assertj.core.data.Offset.offset(2.0));
    }

    @Test void lightBehindTheFacetGivesOnlyAmbient() {
        Lighting l = overhead().withLight(Light.white(0.5, 0.5, -1));
        assertThat(onePixel(Shading.PHONG, l)).isEqualTo(Math.round(0.1 * C * 255));
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = "FLAT", mode = EnumSource.Mode.EXCLUDE)
    void lightOnTheLeftLightsTheBumpsLeftFlank(Shading shading) {
        int w = 64, h = 64;
        RgbaImage out = ReferenceRenderer.render(TestSurfaces.uniform(w, h, GREY), TestSurfaces.bump(w, h, 8, 12), shading,
                Lighting.defaults().withLight(Light.white(-0.5, 0.5, 0.3)).withSpecular(0.2));
        double left = ImageComparison.meanBrightness(out, 20, 28, 28, 36), right = ImageComparison.meanBrightness(out, 36, 28, 44, 36);
        assertThat(left).isGreaterThan(right + 20);
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = "FLAT", mode = EnumSource.Mode.EXCLUDE)
    void lightAboveLightsTheBumpsUpperFlank(Shading shading) {
        int w = 64, h = 64;
        RgbaImage out = ReferenceRenderer.render(TestSurfaces.uniform(w, h, GREY), TestSurfaces.bump(w, h, 8, 12), shading,
                Lighting.defaults().withLight(Light.white(0.5, -0.5, 0.3)).withSpecular(0.2));
        double top = ImageComparison.meanBrightness(out, 28, 20, 36, 28), bottom = ImageComparison.meanBrightness(out, 28, 36, 36, 44);
        assertThat(top).isGreaterThan(bottom + 20);
    }
}
