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
 * reference's ray march, with {@link ReliefRenderingTest}'s tolerance. Both lights stand low along a baked azimuth
 * (180 degrees, from the left) over a crowded field, so that the shadows change the image by several times the
 * tolerance: an OSMesa build that dropped the directional shadows fails the comparison, not only the scene check.
 */
class DirectionalReliefTest {
    /** How many times the comparison's mean tolerance the shadows must change the reference image by. */
    private static final double SHADOW_MARGIN = 4;

    static Stream<Arguments> scenes() {
        Lighting low = Lighting.defaults().withLight(Light.towards(-1, 0, 0.18));   // 10 degrees above the canvas
        Lighting raking = Lighting.defaults().withMode(RenderMode.DEFAULT.withKind(RenderMode.Kind.RAKING).withRaking(10, 180));
        return Stream.of(Arguments.of("directional-shadows", low), Arguments.of("raking-mode", raking));
    }

    @ParameterizedTest(name = "{0}") @MethodSource("scenes")
    void osMesaMatchesTheReference(String name, Lighting lighting) {
        int w = 96, h = 72;
        RgbaImage colour = TestSurfaces.painting(w, h, 5);
        HeightMap heights = ReliefScenes.blobs(w, h, 6, 45);
        try {
            ReliefRenderingTest.open();
            RgbaImage expected = ReliefRenderingTest.render(ReliefRenderingTest.Host.REFERENCE, colour, heights, 8, Relief.DEFAULT, Shading.PHONG, lighting);
            RgbaImage actual = ReliefRenderingTest.render(ReliefRenderingTest.Host.OSMESA, colour, heights, 8, Relief.DEFAULT, Shading.PHONG, lighting);
            // the same relief with the shadows alone switched off: what a host without directional shadows would draw
            RgbaImage unshadowed = ReliefRenderingTest.render(ReliefRenderingTest.Host.REFERENCE, colour, heights, 8,
                    Relief.DEFAULT.withShadows(false), Shading.PHONG, lighting);
            assertThat(InspectionModesTest.meanDifference(expected, unshadowed)).as(name + ": what the shadows change, levels")
                    .isGreaterThan(SHADOW_MARGIN * ReliefRenderingTest.MEAN_TOLERANCE);
            ReliefRenderingTest.assertClose("relief-" + name, expected, actual);
        } finally {
            ReliefRenderingTest.close();
        }
    }
}
