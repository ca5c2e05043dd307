package org.treps.compose;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.filters.FilterChain;
import org.treps.model.Painting;

/** Colour compositing rides along the height pass without changing it, and any thread count gives the same colours. */
class ColourCompositingTest {
    private static final BuildOptions.Colour KM_WHITE = new BuildOptions.Colour(ColourMix.KM, ColourCanvas.WHITE);

    @Test void heightsAndNormalsAreBitIdenticalWithColourOnOrOff() {
        Painting p = SyntheticPaintings.small();
        Surface plain = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD, BuildOptions.defaults().withThreads(2));
        Surface coloured = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD, BuildOptions.defaults().withThreads(2).withColour(KM_WHITE));
        assertThat(plain.colour()).isNull();
        assertThat(coloured.heightMap().data()).containsExactly(plain.heightMap().data());
        assertThat(coloured.normalMap()).isEqualTo(plain.normalMap());
    }

    @Test void anyThreadCountGivesTheSameColours() {
        Painting p = SyntheticPaintings.small();
        Surface one = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD, BuildOptions.defaults().withThreads(1).withColour(KM_WHITE));
        Surface four = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD, BuildOptions.defaults().withThreads(4).withColour(KM_WHITE));
        assertThat(four.colour()).isEqualTo(one.colour());
    }

    @Test void alphaCompositingOverWhiteIsThePaintingsOwnColourImage() {
        // SyntheticPaintings makes its colour image by alpha blending over white in 0..1 floats
        Painting p = SyntheticPaintings.small();
        Surface s = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD,
                BuildOptions.defaults().withColour(new BuildOptions.Colour(ColourMix.ALPHA, ColourCanvas.WHITE)));
        int[] a = s.colour().pixels(), b = p.colour().pixels();
        for (int i = 0; i < a.length; i++)
            for (int sh = 0; sh < 24; sh += 8) assertThat(Math.abs(((a[i] >> sh) & 255) - ((b[i] >> sh) & 255))).isLessThanOrEqualTo(1);
    }

    @Test void aChainWithoutStrokeFiltersStillCompositesTheStrokes() {
        Painting p = SyntheticPaintings.small();
        FilterChain textureOnly = SurfaceBuilderTest.STANDARD.withStrokeFilters(java.util.List.of());
        Surface withPass = SurfaceBuilder.build(p, textureOnly, BuildOptions.defaults().withColour(KM_WHITE));
        Surface withStrokes = SurfaceBuilder.build(p, SurfaceBuilderTest.STANDARD, BuildOptions.defaults().withColour(KM_WHITE));
        assertThat(withPass.colour()).isEqualTo(withStrokes.colour());
    }
}
