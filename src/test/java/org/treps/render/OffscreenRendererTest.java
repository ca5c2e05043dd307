package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.reference.ReferenceRenderer;

/**
 * The shaders and the DOT3 combiners run through OSMesa (no X server) against the CPU reference.
 * Tolerance: every channel within 2/255, except at most 0.2% of pixels within 24/255 (measured on Mesa 22.3 llvmpipe: worst 1/255) — GLSL evaluates in
 * float, the reference in double, so pixels right at a cut-off (n.l = 0, a saturating highlight) may land
 * on different sides of it.
 */
class OffscreenRendererTest {
    static final ImageComparison TOLERANCE = new ImageComparison(2, 0.002, 24);
    private static final int W = 96, H = 64;   // not square: a wrong aspect or a swapped axis shows
    private static OffscreenRenderer renderer;
    private static CanvasTextures textures;
    private static RgbaImage colour;
    private static NormalMap normals;

    @BeforeAll static void open() {
        renderer = OffscreenRenderer.open();
        colour = TestSurfaces.painting(W, H, 11);
        normals = TestSurfaces.bumpy(W, H, 12);
        textures = renderer.upload(colour, normals, notice -> { throw new AssertionError(notice); });
    }

    @AfterAll static void close() {
        textures.close();
        renderer.close();
    }

    static Stream<Arguments> lightings() {
        Lighting base = Lighting.defaults();
        List<Arguments> cases = new ArrayList<>();
        Lighting[] lightings = {
                base,
                base.withLight(Light.warm(0.9, 0.2, 0.4)).withShininess(80),
                base.withLight(new Light(0.1, 0.85, 0.25, 0.3, 0.6, 1.0)).withAttenuationRadius(1.5).withBumpStrength(2.5),
                base.withLights(List.of(Light.white(0.2, 0.2, 0.5), Light.warm(0.8, 0.7, 0.3))).withViewer(0.3, 0.6, 1.5),
                base.withLights(List.of(Light.white(0.5, 0.5, 0.2), new Light(0, 1, 0.6, 0.2, 0.2, 0.9), Light.warm(1.2, 0, 0.8)))
                        .withMicrofacets(0.15, 0.6).withMaterial(0.05, 0.7, 0.8, 12),
        };
        for (Shading s : Shading.values())
            for (int i = 0; i < lightings.length; i++) cases.add(Arguments.of(s, i, lightings[i]));
        return cases.stream();
    }

    @ParameterizedTest(name = "{0} lighting {1}") @MethodSource("lightings")
    void matchesTheCpuReference(Shading shading, int index, Lighting lighting) {
        RgbaImage expected = ReferenceRenderer.render(colour, normals, shading, lighting);
        RgbaImage actual = renderer.render(textures, shading, lighting, W, H);
        assertThat(TOLERANCE.compare("osmesa-" + shading.cliName() + "-" + index, expected, actual)).isNull();
    }

    @ParameterizedTest @EnumSource(Shading.class)
    void aFlatCanvasUnderADistantLightIsUniform(Shading shading) {
        try (CanvasTextures flat = renderer.upload(TestSurfaces.uniform(W, H, 0x9a7b5c), NormalMap.flat(W, H), n -> {})) {
            Lighting distant = Lighting.defaults().withLight(Light.white(0.5, 0.5, 1e4)).withSpecular(0);
            RgbaImage out = renderer.render(flat, shading, distant, W, H);
            int first = out.argb(0, 0);
            for (int p : out.pixels()) assertThat(ImageComparison.maxChannelDifference(p, first)).isLessThanOrEqualTo(1);
        }
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = "FLAT", mode = EnumSource.Mode.EXCLUDE)
    void lightOnTheLeftLightsTheBumpsLeftFlank(Shading shading) {
        try (CanvasTextures bump = renderer.upload(TestSurfaces.uniform(64, 64, 0x808080), TestSurfaces.bump(64, 64, 8, 12), n -> {})) {
            RgbaImage out = renderer.render(bump, shading, Lighting.defaults().withLight(Light.white(-0.5, 0.5, 0.3)).withSpecular(0.2), 64, 64);
            double left = ImageComparison.meanBrightness(out, 20, 28, 28, 36), right = ImageComparison.meanBrightness(out, 36, 28, 44, 36);
            assertThat(left).isGreaterThan(right + 20);
            out = renderer.render(bump, shading, Lighting.defaults().withLight(Light.white(0.5, -0.5, 0.3)).withSpecular(0.2), 64, 64);
            double top = ImageComparison.meanBrightness(out, 28, 20, 36, 28), bottom = ImageComparison.meanBrightness(out, 28, 36, 36, 44);
            assertThat(top).as("light above the canvas (y < 0) lights the upper flank").isGreaterThan(bottom + 20);
        }
    }

    @ParameterizedTest @EnumSource(value = Shading.class, names = {"PHONG", "BLINN_PHONG", "COOK_TORRANCE"})
    void movingTheLightMovesTheHighlightTheSameWay(Shading shading) {
        try (CanvasTextures flat = renderer.upload(TestSurfaces.uniform(W, H, 0x404040), NormalMap.flat(W, H), n -> {})) {
            Lighting l = Lighting.defaults().withMaterial(0, 0.2, 1, 60).withViewer(0.5, 0.5, 1).withMicrofacets(0.2, 0.5);
            int[] a = brightest(renderer.render(flat, shading, l.withLight(Light.white(0.3, 0.3, 0.5)), W, H));
            int[] right = brightest(renderer.render(flat, shading, l.withLight(Light.white(0.7, 0.3, 0.5)), W, H));
            int[] down = brightest(renderer.render(flat, shading, l.withLight(Light.white(0.3, 0.7, 0.5)), W, H));
            assertThat(right[0]).as("highlight x after moving the light right").isGreaterThan(a[0] + 5);
            assertThat(Math.abs(right[1] - a[1])).isLessThanOrEqualTo(2);
            assertThat(down[1]).as("highlight row after moving the light down the canvas").isGreaterThan(a[1] + 5);
            assertThat(Math.abs(down[0] - a[0])).isLessThanOrEqualTo(2);
        }
    }

    /** Centroid of the brightest pixels: x, y. */
    static int[] brightest(RgbaImage image) {
        int max = 0;
        for (int p : image.pixels()) max = Math.max(max, p >> 8 & 0xff);
        long sx = 0, sy = 0, n = 0;
        for (int y = 0; y < image.height(); y++)
            for (int x = 0; x < image.width(); x++)
                if ((image.argb(x, y) >> 8 & 0xff) >= max - 2) { sx += x; sy += y; n++; }
        return new int[] {(int) (sx / n), (int) (sy / n)};
    }

    @Test void rendersAtAnyOutputSize() {
        RgbaImage out = renderer.render(textures, Shading.PHONG, Lighting.defaults(), 2 * W + 1, H / 2);
        assertThat(out.width()).isEqualTo(2 * W + 1);
        assertThat(out.height()).isEqualTo(H / 2);
        RgbaImage reference = ReferenceRenderer.render(colour, normals, Shading.PHONG, Lighting.defaults());
        // the top-left and bottom-right corners of the canvas land on the output's corners
        assertThat(ImageComparison.maxChannelDifference(out.argb(0, 0), reference.argb(0, 0))).isLessThan(24);
        assertThat(ImageComparison.maxChannelDifference(out.argb(2 * W, H / 2 - 1), reference.argb(W - 1, H - 1))).isLessThan(24);
    }

    @Test void texturesOverTheLimitAreShrunkWithANotice() {
        List<String> notices = new ArrayList<>();
        try (OffscreenRenderer small = OffscreenRenderer.open(32);
             CanvasTextures t = small.upload(colour, normals, notices::add)) {
            RgbaImage out = small.render(t, Shading.PHONG, Lighting.defaults(), 32, 22);
            assertThat(notices).singleElement().asString().contains("32").contains("shrunk by 3");
            RgbaImage expected = ReferenceRenderer.render(TextureFit.shrink(colour, 3), TextureFit.shrink(normals, 3), Shading.PHONG, Lighting.defaults());
            assertThat(TOLERANCE.compare("osmesa-shrunk", expected, out)).isNull();
        }
    }

    @Test void manyRenderersInOneJvmOpenAndClose() {
        for (int i = 0; i < 12; i++) {
            try (OffscreenRenderer r = OffscreenRenderer.open();
                 CanvasTextures t = r.upload(colour, normals, n -> {})) {
                assertThat(r.maxTextureSize()).isGreaterThanOrEqualTo(4096);
                assertThat(r.render(t, Shading.values()[i % Shading.values().length], Lighting.defaults(), 40, 30).width()).isEqualTo(40);
            }
        }
        // the class's own renderer still works after the others closed
        assertThat(renderer.render(textures, Shading.FLAT, Lighting.defaults(), W, H)).isEqualTo(colour);
    }
}
