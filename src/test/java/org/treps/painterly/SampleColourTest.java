package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.Set;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.ColourMix;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Colour compositing on the bundled samples, whose painting.png the painterly renderer made by alpha
 * compositing the very atlas pixels over the photo's mean colour (PaintCanvas).
 */
class SampleColourTest {
    private static final Path SAMPLES = Path.of("samples");

    @ParameterizedTest
    @CsvSource({"chelsea-strokes, chelsea", "coffee-strokes, coffee", "astronaut-dabs, astronaut"})
    void alphaOverThePaintersGroundReproducesPaintingPngWithinOneLevel(String sample, String photo) {
        Painting p = PaintingFiles.open(SAMPLES.resolve(sample));
        RgbaImage composed = build(p, ColourMix.ALPHA, paintersGround(p, photo));
        // the painter's ground is the photo's mean in float; ours is that mean rounded to levels
        assertThat(maxDifference(composed, p.colour())).isLessThanOrEqualTo(1);
    }

    @ParameterizedTest
    @ValueSource(strings = {"chelsea-strokes", "astronaut-dabs"})
    void alphaOverWhiteDiffersOnlyWhereTheGroundShows(String sample) {
        Painting p = PaintingFiles.open(SAMPLES.resolve(sample));
        RgbaImage white = build(p, ColourMix.ALPHA, ColourCanvas.WHITE);
        int[] a = white.pixels(), b = p.colour().pixels();
        int differ = 0;
        for (int i = 0; i < a.length; i++) if (a[i] != b[i]) differ++;
        // the painter covers every pixel to at least half coverage (PaintCanvas.COVERED), not always fully
        assertThat((double) differ / a.length).isLessThan(0.05);
    }

    @ParameterizedTest
    @ValueSource(strings = {"chelsea-strokes", "coffee-strokes"})
    void kubelkaMunkMixesEveryPaletteColourWithItselfIntoItself(String sample) {
        Painting p = PaintingFiles.open(SAMPLES.resolve(sample));
        Set<Integer> palette = new LinkedHashSet<>();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) {
                Stroke s = c.next();
                palette.add(((SmoothStroke) s).colourRgb());
            }
        }
        assertThat(palette).hasSizeGreaterThan(50);
        for (int colour : palette) {
            ColourCanvas canvas = ColourMix.KM.canvas(2, 1, colour);
            canvas.paint(new RgbaImage(2, 1, new int[] {0x80000000 | colour, 0xFF000000 | colour}), 0, 0);
            for (int px : canvas.image().pixels())
                assertThat(channelDifference(px, colour)).as("%06X mixed with itself gives %06X", colour, px & 0xFFFFFF).isLessThanOrEqualTo(2);
        }
    }

    private static RgbaImage build(Painting p, ColourMix mix, int ground) {
        Surface s = SurfaceBuilder.build(p, ChainPresets.presetOrFile("standard"),
                BuildOptions.defaults().withColour(new BuildOptions.Colour(mix, ground)));
        return s.colour();
    }

    /** The ground PainterlyRenderer used: the mean colour of the photo at the painting's width. */
    private static int paintersGround(Painting p, String photo) {
        RgbaImage scaled = PainterlyRenderer.resize(ImageFiles.read(SAMPLES.resolve("photos/" + photo + ".jpg")), p.width());
        float[] mean = ColourPlanes.of(scaled).mean();
        return ColourPlanes.level(mean[0]) << 16 | ColourPlanes.level(mean[1]) << 8 | ColourPlanes.level(mean[2]);
    }

    static int maxDifference(RgbaImage a, RgbaImage b) {
        int max = 0;
        for (int i = 0; i < a.pixels().length; i++) max = Math.max(max, channelDifference(a.pixels()[i], b.pixels()[i]));
        return max;
    }

    private static int channelDifference(int x, int y) {
        int d = 0;
        for (int sh = 0; sh < 24; sh += 8) d = Math.max(d, Math.abs(((x >> sh) & 255) - ((y >> sh) & 255)));
        return d;
    }
}
