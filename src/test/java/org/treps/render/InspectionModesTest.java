package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.reference.ReferenceRenderer;

/**
 * The inspection modes and directional lights through OSMesa against the CPU reference, with the tolerance of
 * {@link OffscreenRendererTest}, and the properties issue 13 asks of them.
 */
class InspectionModesTest {
    private static final int W = 96, H = 64;
    private static OffscreenRenderer renderer;
    private static CanvasTextures textures;
    private static RgbaImage colour;
    private static NormalMap normals;

    @BeforeAll static void open() {
        renderer = OffscreenRenderer.open();
        colour = TestSurfaces.painting(W, H, 21);
        normals = TestSurfaces.bumpy(W, H, 22);
        textures = renderer.upload(colour, normals, notice -> { throw new AssertionError(notice); });
    }

    @AfterAll static void close() {
        textures.close();
        renderer.close();
    }

    private static Lighting lighting(RenderMode.Kind kind) {
        return Lighting.defaults().withLights(List.of(Light.white(0.2, 0.3, 0.5), Light.towards(0.6, -0.3, 0.7).withColour(0.5, 0.6, 0.9)))
                .withMode(RenderMode.DEFAULT.withKind(kind).withUnsharp(1.5, 2));
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "BLINN_PHONG", "COOK_TORRANCE"})
    void everyModeMatchesTheReference(Shading shading) {
        for (RenderMode.Kind kind : RenderMode.Kind.values()) {
            Lighting l = lighting(kind);
            RgbaImage gpu = renderer.render(textures, shading, l, W, H);
            RgbaImage cpu = ReferenceRenderer.render(colour, normals, shading, l);
            String failure = OffscreenRendererTest.TOLERANCE.compare("mode-" + shading.cliName() + "-" + kind.cliName(), cpu, gpu);
            assertThat(failure).as(kind.cliName()).isNull();
        }
    }

    @Test void theModesLookDifferentFromDefault() {
        RgbaImage plain = ReferenceRenderer.render(colour, normals, Shading.PHONG, lighting(RenderMode.Kind.DEFAULT));
        for (RenderMode.Kind kind : List.of(RenderMode.Kind.SPECULAR_ENHANCEMENT, RenderMode.Kind.DIFFUSE_GAIN, RenderMode.Kind.RAKING,
                RenderMode.Kind.NORMALS)) {
            RgbaImage m = ReferenceRenderer.render(colour, normals, Shading.PHONG, lighting(kind));
            assertThat(meanDifference(plain, m)).as(kind.cliName()).isGreaterThan(8);
        }
        // these bumps are smooth, so sharpening them changes little, but it does change them
        RgbaImage sharpened = ReferenceRenderer.render(colour, normals, Shading.PHONG, lighting(RenderMode.Kind.UNSHARP));
        assertThat(meanDifference(plain, sharpened)).isGreaterThan(0.3);
    }

    @Test void normalsModeShowsTheNormalMapColours() {
        RgbaImage shown = renderer.render(textures, Shading.PHONG, lighting(RenderMode.Kind.NORMALS), W, H);
        byte[] stored = NormalTexture.encode(normals, 1.0);
        int worst = 0;
        for (int i = 0; i < W * H; i++)
            for (int c = 0; c < 3; c++)
                worst = Math.max(worst, Math.abs((shown.pixels()[i] >> (16 - 8 * c) & 0xff) - (stored[3 * i + c] & 0xff)));
        assertThat(worst).isLessThanOrEqualTo(3);
    }

    @Test void specularEnhancementIsGreyAndRakingSkimsTheCanvas() {
        RgbaImage se = ReferenceRenderer.render(colour, normals, Shading.PHONG, lighting(RenderMode.Kind.SPECULAR_ENHANCEMENT).withLight(Light.white(0.5, 0.5, 1)));
        for (int p : se.pixels()) assertThat((p >> 16 & 0xff)).isEqualTo(p & 0xff);   // white light on grey: r = b
        Light raking = RenderMode.DEFAULT.rakingLight(Light.white(0, 0, 0));
        assertThat(raking.directional()).isTrue();
        assertThat(Math.toDegrees(Math.asin(raking.z()))).isBetween(5.0, 15.0);
        assertThat(raking.x()).isLessThan(-0.9);   // 180 degrees: from the left
    }

    @Test void diffuseGainOfOneIsDefaultDiffuse() {
        Lighting diffuseOnly = lighting(RenderMode.Kind.DEFAULT).withSpecular(0);
        RgbaImage plain = ReferenceRenderer.render(colour, normals, Shading.PHONG, diffuseOnly);
        RgbaImage gainOne = ReferenceRenderer.render(colour, normals, Shading.PHONG,
                diffuseOnly.withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.DIFFUSE_GAIN).withGain(1)));
        assertThat(gainOne).isEqualTo(plain);
    }

    /** RTI's images: the GPU with the options of `treps rti`'s doc line equals the CPU diffuse render. */
    @Test void directionalDiffuseOnTheGpuEqualsTheCpu() {
        for (Light l : List.of(Light.towards(0, 0, 1), Light.towards(-0.5, 0.7, 0.4), Light.towards(0.9, 0.1, 0.2))) {
            Lighting d = Lighting.defaults().withLight(l).withMaterial(0, 1, 0, 32);
            String failure = OffscreenRendererTest.TOLERANCE.compare("rti-diffuse", ReferenceRenderer.render(colour, normals, Shading.PHONG, d),
                    renderer.render(textures, Shading.PHONG, d, W, H));
            assertThat(failure).isNull();
        }
    }

    static double meanDifference(RgbaImage a, RgbaImage b) {
        double sum = 0;
        for (int i = 0; i < a.pixels().length; i++)
            for (int s = 0; s <= 16; s += 8) sum += Math.abs((a.pixels()[i] >> s & 0xff) - (b.pixels()[i] >> s & 0xff));
        return sum / (3.0 * a.pixels().length);
    }
}
