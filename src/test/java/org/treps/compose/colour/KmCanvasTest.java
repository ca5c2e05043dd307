package org.treps.compose.colour;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.treps.model.RgbaImage;

/**
 * The 16-bit Kubelka-Munk canvas against the straightforward 17-float one ({@link FloatKmCanvas}) on seeded random
 * strokes, within the tolerance docs/colour.md states: before rounding to 8 bits at most 0.1 CIEDE2000 apart, after
 * it at most one level in a channel.
 */
class KmCanvasTest {
    private static final double MAX_DE2000 = 0.1;

    @Test void randomStrokesComeOutAsOnTheFloatCanvas() {
        SplittableRandom r = new SplittableRandom(26);
        int w = 96, h = 80;
        int[] palette = new int[40];
        for (int i = 0; i < palette.length; i++) palette[i] = r.nextInt(1 << 24);
        ColourCanvas coded = ColourMix.KM.canvas(w, h, ColourCanvas.WHITE), reference = new FloatKmCanvas(w, h, ColourCanvas.WHITE);
        for (int s = 0; s < 3000; s++) {
            int sw = 1 + r.nextInt(40), sh = 1 + r.nextInt(40);
            int[] px = new int[sw * sh];
            int rgb = palette[r.nextInt(palette.length)];
            boolean faint = r.nextInt(3) == 0;
            for (int i = 0; i < px.length; i++) {
                // soft edges and faint glazes: many partial coverages, where rounding could pile up
                int a = faint ? 1 + r.nextInt(12) : r.nextInt(4) == 0 ? 255 : r.nextInt(256);
                px[i] = a << 24 | rgb;
            }
            RgbaImage stroke = new RgbaImage(sw, sh, px);
            int x = r.nextInt(-sw / 2, w), y = r.nextInt(-sh / 2, h);
            coded.paint(stroke, x, y);
            reference.paint(stroke, x, y);
        }
        assertClose(coded, reference, w, h, "random strokes");
    }

    /**
     * A pixel given 2,000 coats of 1 to 3 in 255 of one paint: each step is smaller than half a code, so a canvas
     * that rounded each to nearest would stop moving (up to 5 levels off, tried); the dithered rounding keeps going.
     */
    @Test void manyFaintCoatsAddUpAsInFloat() {
        SplittableRandom r = new SplittableRandom(5);
        for (int t = 0; t < 20; t++) {
            int under = r.nextInt(1 << 24), over = r.nextInt(1 << 24);
            ColourCanvas coded = ColourMix.KM.canvas(1, 1, under), reference = new FloatKmCanvas(1, 1, under);
            for (int s = 0; s < 2000; s++) {
                RgbaImage stroke = new RgbaImage(1, 1, new int[] {(1 + r.nextInt(3)) << 24 | over});
                coded.paint(stroke, 0, 0);
                reference.paint(stroke, 0, 0);
                if (s % 100 == 99) assertClose(coded, reference, 1, 1, String.format("%06X over %06X, %d coats", over, under, s + 1));
            }
        }
    }

    @Test void theSameStrokesGiveTheSameColours() {
        // the dither is seeded: two canvases painted alike are alike, pixel for pixel
        ColourCanvas a = ColourMix.KM.canvas(8, 8, ColourCanvas.WHITE), b = ColourMix.KM.canvas(8, 8, ColourCanvas.WHITE);
        SplittableRandom r = new SplittableRandom(3);
        for (int s = 0; s < 50; s++) {
            int[] px = new int[16];
            for (int i = 0; i < px.length; i++) px[i] = r.nextInt(1, 255) << 24 | r.nextInt(1 << 24);
            RgbaImage stroke = new RgbaImage(4, 4, px);
            int x = r.nextInt(-2, 8), y = r.nextInt(-2, 8);
            a.paint(stroke, x, y);
            b.paint(stroke, x, y);
        }
        assertThat(a.image()).isEqualTo(b.image());
    }

    @Test void aFullPaintCacheStartsAgainWithoutChangingAColour() {
        // the cache holds fits, which depend on the colour alone: a canvas that keeps 3 paints paints as one that keeps all
        ColourCanvas all = ColourMix.KM.canvas(16, 16, ColourCanvas.WHITE), few = new KmCanvas(16, 16, ColourCanvas.WHITE, 3);
        SplittableRandom r = new SplittableRandom(9);
        for (int s = 0; s < 200; s++) {
            int[] px = new int[25];
            for (int i = 0; i < px.length; i++) px[i] = r.nextInt(1, 256) << 24 | r.nextInt(1 << 24);
            RgbaImage stroke = new RgbaImage(5, 5, px);
            int x = r.nextInt(-2, 16), y = r.nextInt(-2, 16);
            all.paint(stroke, x, y);
            few.paint(stroke, x, y);
        }
        assertThat(few.image()).isEqualTo(all.image());
    }

    private static void assertClose(ColourCanvas got, ColourCanvas want, int w, int h, String what) {
        int[] g = got.image().pixels(), e = want.image().pixels();
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double[] a = FloatKmCanvas.linear(got, x, y), b = FloatKmCanvas.linear(want, x, y);
                assertThat(DeltaE.ciede2000(DeltaE.lab(a[0], a[1], a[2]), DeltaE.lab(b[0], b[1], b[2])))
                        .as("%s: CIEDE2000 at %d,%d", what, x, y).isLessThanOrEqualTo(MAX_DE2000);
                int p = g[y * w + x], q = e[y * w + x];
                for (int sh = 0; sh < 24; sh += 8)
                    assertThat(Math.abs(((p >> sh) & 255) - ((q >> sh) & 255))).as("%s: %06X against %06X at %d,%d", what,
                            p & 0xFFFFFF, q & 0xFFFFFF, x, y).isLessThanOrEqualTo(1);
            }
    }
}
