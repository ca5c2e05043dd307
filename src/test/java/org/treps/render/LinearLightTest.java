package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.Test;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.reference.ReferenceRenderer;

/** Linear light: the colour decoded from sRGB, lit, the sum encoded back; OSMesa matches the CPU reference. */
class LinearLightTest {
    private static final int W = 160, H = 120;
    /** Diffuse only, one light at infinity 60 degrees from the canvas normal: n.l = 0.5 on a flat canvas. */
    private static final Lighting HALF = Lighting.defaults().withLight(Light.towards(Math.sqrt(0.75), 0, 0.5)).withMaterial(0, 1, 0, 32);

    @Test void halfTheLightIsHalfTheLinearAlbedoNotHalfTheSrgbLevel() {
        RgbaImage grey = TestSurfaces.uniform(W, H, 0x808080);
        NormalMap flat = NormalMap.flat(W, H);
        // level 128 is linear 0.2159; half of it, 0.1079, encodes to 0.3622: level 92.4. Lit as stored: 0.5 * 128 = 64. The
        // flat normal's 8-bit texel (128, 128, 255) leans 0.2 degrees towards the light: n.l 0.503, level 92.6, 93
        assertThat(ReferenceRenderer.render(grey, flat, Shading.PHONG, HALF.withLinearLight(true)).pixels()[W * H / 2] & 0xff).isBetween(92, 93);
        assertThat(ReferenceRenderer.render(grey, flat, Shading.PHONG, HALF).pixels()[W * H / 2] & 0xff).isEqualTo(64);
        // full light on the facet gives the colour back, every level
        Lighting full = HALF.withLight(Light.towards(0, 0, 1)).withLinearLight(true);
        for (int level = 0; level < 256; level += 5) {
            int rgb = level << 16 | (255 - level) << 8 | level / 2;
            int out = ReferenceRenderer.render(TestSurfaces.uniform(4, 4, rgb), NormalMap.flat(4, 4), Shading.PHONG, full).pixels()[5];
            assertThat(out & 0xffffff).as("level %d", level).isEqualTo(rgb);
        }
    }

    @Test void onlyALitVariantCompilesTheSwitch() {
        Lighting on = Lighting.defaults().withLinearLight(true);
        assertThat(ShaderVariant.of(Shading.PHONG, on, Relief.NONE).defines()).contains("LINEAR_LIGHT");
        assertThat(ShaderVariant.of(Shading.PHONG, Lighting.defaults(), Relief.NONE).defines()).doesNotContain("LINEAR_LIGHT");
        assertThat(ShaderVariant.of(Shading.FLAT, on, Relief.NONE).defines()).isEmpty();
        assertThat(ShaderVariant.of(Shading.PHONG, on.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.NORMALS)), Relief.NONE).defines())
                .doesNotContain("LINEAR_LIGHT");
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "BLINN_PHONG", "COOK_TORRANCE"})
    void osMesaMatchesTheCpuReference(Shading shading) {
        RgbaImage colour = TestSurfaces.painting(W, H, 61);
        NormalMap normals = TestSurfaces.bumpy(W, H, 62);
        Lighting lighting = Lighting.defaults().withLights(List.of(Light.white(0.3, 0.3, 0.6), Light.towards(-0.5, 0.2, 0.8).withColour(0.5, 0.45, 0.4)))
                .withLinearLight(true);
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(colour, normals, notice -> { throw new AssertionError(notice); })) {
            RgbaImage gpu = renderer.render(textures, shading, lighting, W, H);
            RgbaImage cpu = ReferenceRenderer.render(colour, normals, shading, lighting);
            assertThat(OffscreenRendererTest.TOLERANCE.compare("linear-" + shading.cliName(), cpu, gpu)).isNull();
            assertThat(OffscreenRendererTest.TOLERANCE.compare("linear-off-" + shading.cliName(), cpu,
                    renderer.render(textures, shading, lighting.withLinearLight(false), W, H))).as("the switch changes the frame").isNotNull();
        }
    }
}
