package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.reference.ReferenceRenderer;

/** The clear coat: a narrow Fresnel highlight at the light's mirror point on a flat canvas; OSMesa matches the CPU reference. */
class VarnishTest {
    private static final int W = 160, H = 120;
    private static final Light LIGHT = Light.white(0.3, 0.35, 0.8);
    /** Diffuse only: the paint's own highlight off, so whatever shines is the varnish. */
    private static final Lighting MATTE = Lighting.defaults().withLight(LIGHT).withSpecular(0);
    private static final Varnish COAT = Varnish.NONE.withGloss(1).withRoughness(0.06);

    @Test void aCoatAddsANarrowHighlightAtTheMirrorPointOfTheLight() {
        RgbaImage grey = TestSurfaces.uniform(W, H, 0x606060);
        NormalMap flat = NormalMap.flat(W, H);
        RgbaImage matte = ReferenceRenderer.render(grey, flat, Shading.PHONG, MATTE);
        RgbaImage coated = ReferenceRenderer.render(grey, flat, Shading.PHONG, MATTE.withVarnish(COAT));
        // where the light's reflection in the plane meets the eye: canvas units, y down, both lights and eye at z > 0
        double lz = LIGHT.z(), vz = MATTE.viewerZ();
        double mx = (LIGHT.x() * vz + MATTE.viewerX() * lz) / (lz + vz), my = (LIGHT.y() * vz + MATTE.viewerY() * lz) / (lz + vz);
        int peak = 0, peakAt = -1, far = 0;
        double sum = 0, sx = 0, sy = 0;
        for (int i = 0; i < W * H; i++) {
            int d = (coated.pixels()[i] & 0xff) - (matte.pixels()[i] & 0xff);
            assertThat(d).as("a coat only adds light").isGreaterThanOrEqualTo(0);
            if (d > peak) { peak = d; peakAt = i; }
            sum += d;
            sx += d * (i % W + 0.5);
            sy += d * (i / W + 0.5);
            double dx = (i % W + 0.5) / W - mx, dy = ((i / W + 0.5) / H - my) * H / W;
            if (Math.hypot(dx, dy) > 0.2) far = Math.max(far, d);
        }
        assertThat(peak).as("the highlight's height in levels").isGreaterThan(60);
        // the highlight's centre of brightness (robust to the clipped top) lies on the mirror point
        assertThat(Math.abs(sx / sum - mx * W)).as("highlight x from the mirror point, px").isLessThan(3.0);
        assertThat(Math.abs(sy / sum - my * H)).as("highlight y from the mirror point, px").isLessThan(3.0);
        assertThat(far).as("levels the coat adds 0.2 canvas widths from the mirror point").isLessThan(peak / 10);
        // the matte render itself has no highlight: it is flat diffuse, brightest under the light, not at the mirror point
        assertThat(maxLevel(matte)).isLessThan(peak + (matte.pixels()[peakAt] & 0xff));
    }

    @Test void theCoatFollowsTheSmoothedSurfaceNotEveryRidge() {
        // ridges four texels apart (two tilted up, two down): the coat's blur, taps two texels apart, levels them
        // exactly, while the paint's own shading follows every ridge
        float[] xyz = new float[3 * W * H];
        for (int i = 0; i < W * H; i++) {
            double tilt = (i % W) % 4 < 2 ? 0.5 : -0.5;
            double len = Math.sqrt(tilt * tilt + 1);
            xyz[3 * i] = (float) (tilt / len);
            xyz[3 * i + 2] = (float) (1 / len);
        }
        NormalMap ridges = new NormalMap(W, H, xyz);
        // dark paint and a half coat, so nothing clips at white and the coat's share can be read off
        RgbaImage grey = TestSurfaces.uniform(W, H, 0x202020);
        Lighting half = MATTE.withVarnish(COAT.withGloss(0.5));
        RgbaImage onRidges = ReferenceRenderer.render(grey, ridges, Shading.PHONG, half);
        RgbaImage onFlat = ReferenceRenderer.render(grey, NormalMap.flat(W, H), Shading.PHONG, half);
        RgbaImage ridgesMatte = ReferenceRenderer.render(grey, ridges, Shading.PHONG, MATTE);
        RgbaImage flatMatte = ReferenceRenderer.render(grey, NormalMap.flat(W, H), Shading.PHONG, MATTE);
        // the coat's share of the light is the same as on a flat canvas, within a few levels
        int worst = 0;
        for (int i = 0; i < W * H; i++) {
            // within two taps (4 texels) of the left and right edges the clamped blur no longer cancels the ridges
            if (i % W < 5 || i % W >= W - 5) continue;
            int coatOnRidges = (onRidges.pixels()[i] & 0xff) - (ridgesMatte.pixels()[i] & 0xff);
            int coatOnFlat = (onFlat.pixels()[i] & 0xff) - (flatMatte.pixels()[i] & 0xff);
            worst = Math.max(worst, Math.abs(coatOnRidges - coatOnFlat));
        }
        // within 8 levels: the ridges' 8-bit normals (184 and 70 for x = +-0.447) do not cancel to exactly flat, and a lobe
        // this sharp turns that into a few levels at its peak
        assertThat(worst).isLessThanOrEqualTo(8);
        int contrast = 0;
        for (int i = 0; i < W * H; i++) contrast = Math.max(contrast, Math.abs((ridgesMatte.pixels()[i] & 0xff) - (flatMatte.pixels()[i] & 0xff)));
        assertThat(contrast).as("the paint itself shows every ridge").isGreaterThanOrEqualTo(8);
    }

    static Stream<Arguments> lit() {
        Lighting bright = Lighting.defaults().withLight(LIGHT);
        return Stream.of(Shading.PHONG, Shading.BLINN_PHONG, Shading.COOK_TORRANCE)
                .flatMap(s -> Stream.of(Arguments.of(s, MATTE.withVarnish(COAT)), Arguments.of(s, bright.withVarnish(COAT.withGloss(0.6).withRoughness(0.12)))));
    }

    @ParameterizedTest(name = "{0} {index}") @MethodSource("lit")
    void osMesaMatchesTheCpuReference(Shading shading, Lighting lighting) {
        RgbaImage colour = TestSurfaces.painting(W, H, 51);
        NormalMap normals = TestSurfaces.bumpy(W, H, 52);
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(colour, normals, notice -> { throw new AssertionError(notice); })) {
            RgbaImage gpu = renderer.render(textures, shading, lighting, W, H);
            RgbaImage cpu = ReferenceRenderer.render(colour, normals, shading, lighting);
            assertThat(OffscreenRendererTest.TOLERANCE.compare("varnish-" + shading.cliName() + "-" + lighting.varnish().gloss(), cpu, gpu)).isNull();
            assertThat(gpu).isNotEqualTo(ReferenceRenderer.render(colour, normals, shading, lighting.withVarnish(Varnish.NONE)));
        }
    }

    private static int maxLevel(RgbaImage img) {
        int max = 0;
        for (int p : img.pixels()) max = Math.max(max, p & 0xff);
        return max;
    }
}
