package org.treps.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;

/**
 * Shadows of directional lights, and the raking mode with its shadows, through OSMesa's horizon map against the
 * reference's ray march, with {@link ReliefRenderingTest}'s tolerance (the two shadow methods differ by design).
 */
class DirectionalReliefTest {
    static Stream<Arguments> scenes() {
        Lighting low = Lighting.defaults().withLight(Light.towards(-0.8, 0.3, 0.35));
        Lighting raking = Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING).withRaking(12, 200));
        return Stream.of(Arguments.of("directional-shadows", low), Arguments.of("raking-mode", raking));
    }

    @ParameterizedTest(name = "{0}") @MethodSource("scenes")
    void osMesaMatchesTheReference(String name, Lighting lighting) {
        int w = 96, h = 72;
        RgbaImage colour = TestSurfaces.painting(w, h, 5);
        HeightMap heights = ReliefScenes.blobs(w, h, 6);
        try {
            ReliefRenderingTest.open();
            RgbaImage expected = ReliefRenderingTest.render(ReliefRenderingTest.Host.REFERENCE, colour, heights, 8, Relief.DEFAULT, Shading.PHONG, lighting);
            RgbaImage actual = ReliefRenderingTest.render(ReliefRenderingTest.Host.OSMESA, colour, heights, 8, Relief.DEFAULT, Shading.PHONG, lighting);
            RgbaImage unshadowed = ReliefRenderingTest.render(ReliefRenderingTest.Host.REFERENCE, colour, heights, 8, Relief.NONE, Shading.PHONG, lighting);
            double sum = 0;
            int outliers = 0;
            for (int i = 0; i < w * h; i++) {
                int a = expected.pixels()[i], b = actual.pixels()[i];
                for (int shift = 0; shift <= 16; shift += 8) sum += Math.abs((a >> shift & 0xff) - (b >> shift & 0xff)) / 3.0;
                if (ImageComparison.maxChannelDifference(a, b) > ReliefRenderingTest.OUTLIER_LEVELS) outliers++;
            }
            double mean = sum / (w * h), fraction = (double) outliers / (w * h);
            if (mean > ReliefRenderingTest.MEAN_TOLERANCE || fraction > ReliefRenderingTest.OUTLIER_FRACTION)
                ImageComparison.write("relief-" + name, expected, actual);
            assertThat(mean).as(name + ": mean channel difference").isLessThanOrEqualTo(ReliefRenderingTest.MEAN_TOLERANCE);
            assertThat(fraction).as(name + ": pixels over " + ReliefRenderingTest.OUTLIER_LEVELS + " levels").isLessThanOrEqualTo(ReliefRenderingTest.OUTLIER_FRACTION);
            // and the light really casts shadows: the relief darkens the image noticeably
            assertThat(InspectionModesTest.meanDifference(expected, unshadowed)).as(name + ": shadows").isGreaterThan(2);
        } finally {
            ReliefRenderingTest.close();
        }
    }
}
