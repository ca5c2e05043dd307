package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.BufferedImage;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** SSIM against cases whose value is known: identical images, flat images (the luminance term alone), added noise. */
class SsimTest {
    private static final int W = 64, H = 48;

    /** A seeded image with structure: smooth gradients and some stripes. */
    private static double[] pattern() {
        double[] v = new double[W * H];
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) v[y * W + x] = 128 + 60 * Math.sin(x * 0.4) * Math.cos(y * 0.25) + ((x / 4 + y / 4) % 2 == 0 ? 30 : -30);
        return v;
    }

    private static double[] noisy(double[] v, double sigma, long seed) {
        Random r = new Random(seed);
        double[] out = v.clone();
        for (int i = 0; i < out.length; i++) out[i] += sigma * r.nextGaussian();
        return out;
    }

    @Test void identicalImagesScoreOne() {
        double[] v = pattern();
        assertThat(Ssim.of(v, v.clone(), W, H)).isCloseTo(1.0, within(1e-12));
    }

    @Test void flatImagesScoreTheLuminanceTermAlone() {
        // no variance in either: the structure term is C2 / C2, SSIM = (2ab + C1) / (a^2 + b^2 + C1)
        double a = 100, b = 140;
        double[] x = new double[W * H], y = new double[W * H];
        java.util.Arrays.fill(x, a);
        java.util.Arrays.fill(y, b);
        double expected = (2 * a * b + Ssim.C1) / (a * a + b * b + Ssim.C1);
        assertThat(Ssim.of(x, y, W, H)).isCloseTo(expected, within(1e-9));
    }

    @Test void moreNoiseScoresLower() {
        double[] v = pattern();
        double little = Ssim.of(v, noisy(v, 5, 1), W, H), much = Ssim.of(v, noisy(v, 25, 1), W, H);
        assertThat(little).isLessThan(1.0).isGreaterThan(much);
        assertThat(much).isLessThan(0.8);
    }

    @Test void symmetric() {
        double[] v = pattern(), n = noisy(v, 10, 7);
        assertThat(Ssim.of(v, n, W, H)).isCloseTo(Ssim.of(n, v, W, H), within(1e-12));
    }

    @Test void readsTheLuminanceOfImages() {
        BufferedImage a = new BufferedImage(W, H, BufferedImage.TYPE_INT_RGB), b = new BufferedImage(W, H, BufferedImage.TYPE_INT_RGB);
        double[] v = pattern();
        for (int i = 0; i < v.length; i++) {
            int g = (int) Math.max(0, Math.min(255, Math.round(v[i])));
            a.setRGB(i % W, i / W, g * 0x010101);
            b.setRGB(i % W, i / W, (255 - g) * 0x010101);   // the negative: structure reversed
        }
        assertThat(Ssim.of(a, a)).isCloseTo(1.0, within(1e-12));
        assertThat(Ssim.of(a, b)).isLessThan(0);
        assertThatThrownBy(() -> Ssim.of(a, new BufferedImage(W, H + 1, BufferedImage.TYPE_INT_RGB))).hasMessageContaining("one size");
    }
}
