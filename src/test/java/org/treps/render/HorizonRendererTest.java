package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.reference.CancelToken;
import org.treps.render.reference.HorizonRenderer;
import org.treps.render.reference.ReferenceRenderer;
import org.treps.render.reference.RenderCancelledException;

/**
 * The preview's fast path ({@link HorizonRenderer}: horizon-map shadows and occlusion, as the GPU hosts draw them)
 * against the CPU reference's ray march, and its cancellation.
 */
class HorizonRendererTest {
    /** Pixels more than this many levels apart in some channel count as outliers. */
    static final int OUTLIER_LEVELS = 8;

    /**
     * Fast path versus reference on a field of steep seeded blobs (128x96, depth 8 px): the mean channel difference
     * at most {@code mean} levels and at most {@code outliers} of the pixels more than {@value #OUTLIER_LEVELS} levels
     * apart. The preview's own lights (the default light high at the top left, the raking mode's light 10° up from
     * a baked azimuth) are held tight: measured 0.31 levels / 0.15 % and 0.25 / 0.03 %; on the 1024x768 sample 0.28 / 0.31 %
     * and 0.36 / 0.82 % (LitPreviewAgreement, docs/performance.md, "The designer's Lit preview"). Lights between two baked
     * azimuths and near point lights differ by design (an occluder narrower than the 45° between azimuths is seen in
     * part; the horizon ignores the light's distance; docs/decisions/relief-horizon-map.md) and get the GPU hosts'
     * kind of tolerance: measured 0.77 / 2.7 % (directional, 11° off an azimuth), 1.57 / 7.0 % (a raking point light
     * off the left edge), 1.32 / 5.5 % (two wide lights), 0.87 / 0 % (occlusion alone).
     */
    static Stream<Arguments> scenes() {
        return Stream.of(
                Arguments.of("default-light", Lighting.defaults(), Relief.DEFAULT, 1.0, 0.005),
                Arguments.of("raking-mode", Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING)), Relief.DEFAULT, 1.0, 0.005),
                Arguments.of("occlusion-only", Lighting.defaults().withMaterial(0.6, 0.4, 0.2, 32), Relief.NONE.withOcclusion(true), 1.5, 0.005),
                Arguments.of("directional-between-azimuths", Lighting.defaults().withLight(Light.towards(-1, 0.2, 0.3)), Relief.NONE.withShadows(true), 1.5, 0.04),
                Arguments.of("raking-point", Lighting.defaults().withLight(Light.white(-0.2, 0.3, 0.15)), Relief.DEFAULT, 2.5, 0.09),
                Arguments.of("two-lights-wide", Lighting.defaults().withLights(List.of(Light.white(1.2, 0.2, 0.2), Light.warm(0.3, 1.1, 0.25))),
                        Relief.DEFAULT.withLightSize(0.05), 2.5, 0.08));
    }

    @ParameterizedTest(name = "{0}") @MethodSource("scenes")
    void theFastPathMatchesTheRayMarchedReference(String name, Lighting lighting, Relief relief, double mean, double outliers) {
        int w = 128, h = 96;
        double depth = 8;
        RgbaImage colour = TestSurfaces.painting(w, h, 5);
        HeightMap heights = ReliefScenes.blobs(w, h, 6);
        NormalMap normals = ReliefScenes.normals(heights, depth);
        RgbaImage expected = ReferenceRenderer.render(colour, normals, heights, depth, relief, Shading.PHONG, lighting);
        RgbaImage actual = HorizonRenderer.render(colour, normals, ReliefMaps.bake(heights, depth), relief, Shading.PHONG, lighting, new CancelToken());
        Difference d = difference(expected, actual);
        if (d.mean() > mean || d.outliers() > outliers) ImageComparison.write("horizon-" + name, expected, actual);
        assertThat(d.mean()).as(name + ": mean channel difference").isLessThanOrEqualTo(mean);
        assertThat(d.outliers()).as(name + ": fraction of pixels over " + OUTLIER_LEVELS + " levels apart").isLessThanOrEqualTo(outliers);
        // the scene must be one that a fast path without relief, or with it on the wrong side, fails
        Difference flat = difference(expected, ReferenceRenderer.render(colour, normals, Shading.PHONG, lighting));
        assertThat(flat.outliers()).as(name + ": the relief's own effect, fraction of pixels").isGreaterThan(outliers);
        assertThat(d.outliers()).as(name + ": outliers against the relief's own").isLessThanOrEqualTo(0.6 * flat.outliers());
    }

    @Test void withoutReliefItIsTheReferenceExactly() {
        int w = 61, h = 37;   // odd sizes: no row or column is special
        RgbaImage colour = TestSurfaces.painting(w, h, 11);
        NormalMap normals = TestSurfaces.bumpy(w, h, 12);
        HeightMap heights = ReliefScenes.blobs(w, h, 13);
        for (Lighting l : List.of(Lighting.defaults(), Lighting.defaults().withVarnish(Varnish.NONE.withGloss(0.7)),
                Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.DIFFUSE_GAIN).withGain(3)))) {
            RgbaImage expected = ReferenceRenderer.render(colour, normals, Shading.PHONG, l);
            assertThat(HorizonRenderer.render(colour, normals, null, Relief.DEFAULT, Shading.PHONG, l, new CancelToken()).pixels())
                    .as("no relief maps").isEqualTo(expected.pixels());
            assertThat(HorizonRenderer.render(colour, normals, ReliefMaps.bake(heights, 8), Relief.NONE, Shading.PHONG, l, new CancelToken()).pixels())
                    .as("relief maps, relief off").isEqualTo(expected.pixels());
        }
    }

    @Test void aCancelStopsTheRenderWithinTheRowsUnderWay() {
        int w = 256, h = 256, cancelAt = 8;
        RgbaImage colour = TestSurfaces.painting(w, h, 1);
        HeightMap heights = ReliefScenes.blobs(w, h, 2);
        ReliefMaps relief = ReliefMaps.bake(heights, 8);
        CancelToken[] token = new CancelToken[1];
        // cancelled from a rendering thread after a few rows, as the event thread would at any moment
        token[0] = new CancelToken(y -> { if (token[0].rowsDone() >= cancelAt) token[0].cancel(); });
        assertThatThrownBy(() -> HorizonRenderer.render(colour, ReliefScenes.normals(heights, 8), relief, Relief.DEFAULT, Shading.PHONG,
                Lighting.defaults(), token[0])).isInstanceOf(RenderCancelledException.class);
        // every thread that renders rows (the pool's workers and the caller) finishes at most the row it is in
        int threads = ForkJoinPool.getCommonPoolParallelism() + 1;
        assertThat(token[0].rowsAfterCancel()).as("rows finished after the cancel").isLessThanOrEqualTo(threads);
        assertThat(token[0].rowsDone()).isLessThanOrEqualTo(cancelAt + threads).isLessThan(h);
    }

    record Difference(double mean, double outliers) {}

    /** Mean channel difference in levels and the fraction of pixels more than {@link #OUTLIER_LEVELS} apart. */
    static Difference difference(RgbaImage a, RgbaImage b) {
        double sum = 0;
        int outliers = 0, n = a.pixels().length;
        for (int i = 0; i < n; i++) {
            int p = a.pixels()[i], q = b.pixels()[i];
            for (int shift = 0; shift <= 16; shift += 8) sum += Math.abs((p >> shift & 0xff) - (q >> shift & 0xff)) / 3.0;
            if (ImageComparison.maxChannelDifference(p, q) > OUTLIER_LEVELS) outliers++;
        }
        return new Difference(sum / n, (double) outliers / n);
    }
}
