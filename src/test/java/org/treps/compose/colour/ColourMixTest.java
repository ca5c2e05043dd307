package org.treps.compose.colour;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;

/** The two colour mixes on single pixels, where the answer is known: the yellow and blue, white, self-mixes. */
class ColourMixTest {
    private static final int YELLOW = 0xFFFCD300, BLUE_HALF = 0x80002185;

    @Test void kubelkaMunkMixesYellowAndBlueToGreen() {
        int mix = paintOver(ColourMix.KM, ColourCanvas.WHITE, YELLOW, BLUE_HALF);
        float[] hsb = hsb(mix);
        assertThat(hsb[0] * 360).as("hue of %06X", mix & 0xFFFFFF).isBetween(80f, 160f);
        assertThat(hsb[1]).as("saturation of %06X", mix & 0xFFFFFF).isGreaterThan(0.2f);
    }

    @Test void alphaMixesYellowAndBlueAsTheRgbBlend() {
        int mix = paintOver(ColourMix.ALPHA, ColourCanvas.WHITE, YELLOW, BLUE_HALF);
        float a = 128 / 255f;
        int[] want = {Math.round(252 * (1 - a)), Math.round(211 * (1 - a) + 33 * a), Math.round(133 * a)};
        assertThat(new int[] {(mix >> 16) & 255, (mix >> 8) & 255, mix & 255}).containsExactly(want);
        float[] hsb = hsb(mix);
        assertThat(hsb[0] * 360).as("the RGB blend of yellow and blue is an olive, not a green").isLessThan(70f);
    }

    @Test void whiteAtFullCoverageGivesWhiteOverAnything() {
        SplittableRandom r = new SplittableRandom(14);
        for (ColourMix m : ColourMix.values()) {
            for (int i = 0; i < 200; i++) {
                int under = 0xFF000000 | r.nextInt(1 << 24);
                int ground = i == 0 ? 0 : r.nextInt(1 << 24);
                assertThat(paintOver(m, ground, under, 0xFFFFFFFF) & 0xFFFFFF).as("%s white over %06X", m, under & 0xFFFFFF).isEqualTo(0xFFFFFF);
            }
        }
    }

    @Test void theSpectrumOfEveryColourGivesTheColourBack() {
        for (int r = 0; r < 256; r += 17) for (int g = 0; g < 256; g += 17) for (int b = 0; b < 256; b += 17) {
            double[] refl = ReflectanceFit.spectrum(Srgb.linear(r), Srgb.linear(g), Srgb.linear(b));
            for (double v : refl) assertThat(v).isStrictlyBetween(0.0, 1.0);
            double[] rgb = new double[3];
            Spectra.rgb(refl, rgb);
            assertThat(new int[] {Srgb.level(rgb[0]), Srgb.level(rgb[1]), Srgb.level(rgb[2])}).as("%d %d %d", r, g, b)
                    .containsExactly(r, g, b);
        }
    }

    @Test void kubelkaMunkIsItsOwnInverse() {
        for (double ref = 0.001; ref < 1; ref += 0.01) assertThat(KubelkaMunk.reflectance(KubelkaMunk.ks(ref))).isCloseTo(ref, org.assertj.core.data.Offset.offset(1e-9));
    }

    @Test void strokesAreClippedAtTheCanvasEdges() {
        ColourCanvas c = ColourMix.KM.canvas(4, 3, ColourCanvas.WHITE);
        int[] red = new int[9];
        java.util.Arrays.fill(red, 0xFFFF0000);
        c.paint(new RgbaImage(3, 3, red), 2, -1);
        int[] px = c.image().pixels();
        for (int y = 0; y < 3; y++) for (int x = 0; x < 4; x++) {
            boolean covered = x >= 2 && y <= 1;
            assertThat(px[y * 4 + x] & 0xFFFFFF).as("%d,%d", x, y).isEqualTo(covered ? 0xFF0000 : 0xFFFFFF);
        }
    }

    /** One pixel: ground {@code groundRgb}, then each of {@code strokes} (ARGB) laid on it in turn. */
    static int paintOver(ColourMix mix, int groundRgb, int... strokes) {
        ColourCanvas c = mix.canvas(1, 1, groundRgb & 0xFFFFFF);
        for (int s : strokes) c.paint(new RgbaImage(1, 1, new int[] {s}), 0, 0);
        return c.image().pixels()[0];
    }

    static float[] hsb(int rgb) {
        return java.awt.Color.RGBtoHSB((rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255, null);
    }
}
