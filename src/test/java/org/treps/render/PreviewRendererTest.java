package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.HorizonRenderer;
import org.treps.render.reference.PreviewRenderer;
import org.treps.render.reference.RenderCancelledException;

/** The Lit preview's two pictures: a reduced first one scaled up, then the full one, with the horizons kept between changes. */
class PreviewRendererTest {
    private static final int W = 1100, H = 300;   // longer than FIRST_SIDE: shrunk by 3 for the first picture
    private static final double DEPTH = 24;
    private final RgbaImage colour = TestSurfaces.painting(W, H, 21);
    private final HeightMap heights = smooth(W, H);
    private final NormalMap normals = ReliefScenes.normals(heights, DEPTH);

    private PreviewRenderer.Request request(Lighting l, double depth) {
        return new PreviewRenderer.Request(colour, normals, heights, depth, Relief.DEFAULT, Shading.PHONG, l);
    }

    @Test void onlyMapsLongerThanTheFirstSideGetAFirstPicture() {
        RgbaImage small = TestSurfaces.painting(PreviewRenderer.FIRST_SIDE, 40, 1);
        NormalMap flat = TestSurfaces.bump(PreviewRenderer.FIRST_SIDE, 40, 5, 0);
        assertThat(PreviewRenderer.hasFirst(new PreviewRenderer.Request(small, flat, null, DEPTH, Relief.NONE, Shading.PHONG, Lighting.defaults()))).isFalse();
        assertThat(PreviewRenderer.hasFirst(request(Lighting.defaults(), DEPTH))).isTrue();
    }

    @Test void theFirstPictureIsTheFullOneAtLowerResolution() {
        PreviewRenderer r = new PreviewRenderer();
        // one colour: what differs is the shading and the shadows, not a speckle the shrink averages away; measured
        // 0.47 levels and 0.8 % of pixels over 8 apart, and 3.1 levels and 7.7 % for a first picture without shadows
        RgbaImage paint = TestSurfaces.uniform(W, H, 0xb08060);
        Lighting raking = Lighting.defaults().withLight(Light.white(-0.1, 0.4, 0.15));   // long shadows
        var asked = new PreviewRenderer.Request(paint, normals, heights, DEPTH, Relief.DEFAULT, Shading.PHONG, raking);
        RgbaImage first = r.first(asked, new CancelToken()), full = r.full(asked, new CancelToken());
        assertThat(first.width()).isEqualTo(W);
        assertThat(first.height()).isEqualTo(H);
        HorizonRendererTest.Difference d = HorizonRendererTest.difference(full, first);
        if (d.mean() > 1 || d.outliers() > 0.02) ImageComparison.write("preview-first", full, first);
        assertThat(d.mean()).as("mean channel difference of the first picture from the full one").isLessThanOrEqualTo(1.0);
        assertThat(d.outliers()).as("pixels more than 8 levels from the full picture").isLessThanOrEqualTo(0.02);
        var unshadowed = new PreviewRenderer.Request(paint, normals, heights, DEPTH, Relief.NONE, Shading.PHONG, raking);
        assertThat(HorizonRendererTest.difference(full, r.first(unshadowed, new CancelToken())).outliers())
                .as("the first picture without its shadows is farther off").isGreaterThan(0.02);
    }

    @Test void theFullPictureIsTheFastPathsWhateverWasBakedBefore() {
        PreviewRenderer r = new PreviewRenderer();
        Lighting warm = Lighting.defaults().withLight(Light.warm(0.9, 0.2, 0.3));
        for (var c : new Object[][] {{Lighting.defaults(), DEPTH}, {warm, DEPTH}, {warm, 2 * DEPTH}, {Lighting.defaults(), DEPTH}}) {
            Lighting l = (Lighting) c[0];
            double depth = (double) c[1];
            RgbaImage expected = HorizonRenderer.render(colour, normals, ReliefMaps.bake(heights, depth), Relief.DEFAULT, Shading.PHONG, l, new CancelToken());
            assertThat(r.full(request(l, depth), new CancelToken()).pixels()).as(l.light() + ", depth " + depth).isEqualTo(expected.pixels());
        }
    }

    @Test void aCancelledTokenRendersNoRow() {
        CancelToken token = new CancelToken();
        token.cancel();
        PreviewRenderer r = new PreviewRenderer();
        assertThatThrownBy(() -> r.first(request(Lighting.defaults(), DEPTH), token)).isInstanceOf(RenderCancelledException.class);
        assertThatThrownBy(() -> r.full(request(Lighting.defaults(), DEPTH), token)).isInstanceOf(RenderCancelledException.class);
        assertThat(token.rowsDone()).isZero();
    }

    /** Broad seeded bumps a few tens of pixels wide, paint-like at this size: something the shrink keeps. */
    private static HeightMap smooth(int w, int h) {
        java.util.SplittableRandom random = new java.util.SplittableRandom(7);
        double[][] b = new double[30][];
        for (int i = 0; i < b.length; i++) b[i] = new double[] {random.nextDouble(w), random.nextDouble(h), random.nextDouble(10, 30), random.nextDouble(0.3, 1)};
        HeightMap m = new HeightMap(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double z = 0;
                for (double[] k : b) z = Math.max(z, k[3] * Math.exp(-((x - k[0]) * (x - k[0]) + (y - k[1]) * (y - k[1])) / (2 * k[2] * k[2])));
                m.set(x, y, (float) z);
            }
        return m;
    }
}
