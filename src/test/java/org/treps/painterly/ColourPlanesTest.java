package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.model.RgbaImage;

/** The painter's image arithmetic: box-blur Gaussian, resampling, conversions. */
class ColourPlanesTest {
    @ParameterizedTest @ValueSource(doubles = {0.8, 2, 4, 8, 15})
    void threeBoxesHaveTheVarianceOfTheGaussian(double sigma) {
        double variance = 0;
        for (int r : ColourPlanes.boxRadii(sigma)) variance += ((2.0 * r + 1) * (2 * r + 1) - 1) / 12;
        assertThat(Math.sqrt(variance)).isCloseTo(sigma, within(0.1 * sigma));
    }

    @Test void blurOfAnImpulseHasTheGaussiansSpread() {
        int n = 101;
        ColourPlanes p = new ColourPlanes(n, n);
        p.r[50 * n + 50] = 1000;
        ColourPlanes b = p.blurred(4);
        double total = 0, second = 0;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                total += b.r[y * n + x];
                second += b.r[y * n + x] * (x - 50) * (x - 50);
            }
        assertThat(total).isCloseTo(1000, within(0.1));
        assertThat(Math.sqrt(second / total)).isCloseTo(4, within(0.4));
    }

    @Test void blurAndResizeKeepAConstantImageConstant() {
        ColourPlanes p = new ColourPlanes(37, 23);
        java.util.Arrays.fill(p.r, 10);
        java.util.Arrays.fill(p.g, 100);
        java.util.Arrays.fill(p.b, 200);
        for (ColourPlanes q : new ColourPlanes[] {p.blurred(3), p.resized(80, 50), p.resized(9, 5)}) {
            for (float v : q.r) assertThat(v).isCloseTo(10f, within(1e-3f));
            for (float v : q.g) assertThat(v).isCloseTo(100f, within(1e-3f));
            for (float v : q.b) assertThat(v).isCloseTo(200f, within(1e-3f));
        }
    }

    @Test void halvingAveragesAwayTheFinestPattern() {
        // a one-pixel checkerboard: a filter that weighs even and odd source pixels alike turns it mid-grey
        // (the border is left out: there the clamped edge pixel counts twice)
        ColourPlanes p = new ColourPlanes(64, 64);
        for (int y = 0; y < 64; y++) for (int x = 0; x < 64; x++) p.r[y * 64 + x] = ((x + y) & 1) * 255;
        ColourPlanes half = p.resized(32, 32);
        for (int y = 1; y < 31; y++)
            for (int x = 1; x < 31; x++) assertThat(half.r[y * 32 + x]).isCloseTo(127.5f, within(0.01f));
    }

    @Test void rgbaRoundTripIsExactForOpaquePixels() {
        SplittableRandom random = new SplittableRandom(5);
        int[] px = new int[31 * 17];
        for (int i = 0; i < px.length; i++) px[i] = 0xFF000000 | random.nextInt(1 << 24);
        RgbaImage img = new RgbaImage(31, 17, px);
        assertThat(ColourPlanes.of(img).toRgba()).isEqualTo(img);
    }

    @Test void hsvRoundTripIsWithinOneLevel() {
        SplittableRandom random = new SplittableRandom(9);
        for (int i = 0; i < 2000; i++) {
            int rgb = random.nextInt(1 << 24);
            float[] hsv = Hsv.fromRgb(rgb >> 16 & 0xFF, rgb >> 8 & 0xFF, rgb & 0xFF);
            int back = Hsv.toRgb(hsv[0], hsv[1], hsv[2]);
            for (int shift = 0; shift <= 16; shift += 8)
                assertThat(Math.abs((back >> shift & 0xFF) - (rgb >> shift & 0xFF))).isLessThanOrEqualTo(1);
        }
    }
}
