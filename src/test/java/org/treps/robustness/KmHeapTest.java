package org.treps.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.compose.SyntheticPaintings;
import org.treps.compose.colour.ColourCanvas;
import org.treps.compose.colour.FloatKmCanvas;
import org.treps.io.ImageFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Issue 26: a 4096x4096 {@code build --colour-mix km} (height, normal and colour image) runs in a child JVM with a
 * 1 GB heap, where the 17-float canvas alone took 1.1 GB; and its colours are the 17-float reference's within one
 * level, checked on a 256x256 window composited by {@link FloatKmCanvas} from the same strokes. 12,000 strokes cover
 * about half the canvas; {@code -Pheavy} paints 150,000 (every pixel several times over). The child's heap figures go
 * to target/robustness/km-4096-*.txt (docs/performance.md, "Colour compositing");
 * {@code org.treps.bench.compose.SyntheticPaintingFolder} writes the same painting for a build through the launcher.
 */
class KmHeapTest {
    private static final int SIDE = 4096, WINDOW = 256, WX = 1900, WY = 2300;

    @Test void a_4096_km_build_runs_in_1_gb(@TempDir Path dir) throws Exception {
        buildIn1Gb(dir, 12_000);
    }

    @Test void heavy_a_4096_km_build_of_150000_strokes_runs_in_1_gb(@TempDir Path dir) throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(StressTest.HEAVY, "-Pheavy");
        buildIn1Gb(dir, 150_000);
    }

    private static void buildIn1Gb(Path dir, int strokes) throws Exception {
        Painting p = SyntheticPaintings.generate(SIDE, SIDE, strokes, 64, 26);
        Path folder = dir.resolve("p");
        ColourCanvas window = new FloatKmCanvas(WINDOW, WINDOW, ColourCanvas.WHITE);
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, SIDE, SIDE); StrokeCursor c = p.strokes()) {
            // the build composites its own colour: painting.png is only checked for its size, so a blank one does
            w.colourImage(new RgbaImage(SIDE, SIDE));
            w.atlasPage(0, SyntheticPaintings.atlasPage(64, 26));
            while (c.hasNext()) {
                Stroke s = c.next();
                w.stroke(s);
                if (s.x() < WX + WINDOW && s.y() < WY + WINDOW && s.x() + s.width() > WX && s.y() + s.height() > WY)
                    window.paint(s.image(), s.x() - WX, s.y() - WY);
            }
        }
        Path colour = dir.resolve("colour.png");
        ChildJvm r = ChildJvm.run(1024, BuildChild.class.getName(), "build", folder.toString(), "--height", dir.resolve("h.png").toString(),
                "--normal", dir.resolve("n.png").toString(), "--colour", colour.toString(), "--colour-mix", "km");
        Path record = Files.createDirectories(Path.of("target", "robustness")).resolve("km-4096-" + strokes + ".txt");
        Files.writeString(record, r.output());
        assertThat(StressChild.value(r.output(), "exit")).as(r.output()).isEqualTo("0");
        assertThat(dir.resolve("h.png")).isNotEmptyFile();
        assertThat(dir.resolve("n.png")).isNotEmptyFile();

        RgbaImage got = ImageFiles.read(colour);
        assertThat(got.width()).isEqualTo(SIDE);
        int[] want = window.image().pixels(), px = got.pixels();
        int painted = 0;
        for (int y = 0; y < WINDOW; y++)
            for (int x = 0; x < WINDOW; x++) {
                int a = px[(WY + y) * SIDE + WX + x], b = want[y * WINDOW + x];
                if ((b & 0xFFFFFF) != 0xFFFFFF) painted++;
                for (int sh = 0; sh < 24; sh += 8)
                    assertThat(Math.abs(((a >> sh) & 255) - ((b >> sh) & 255))).as("%06X against %06X at %d,%d", a & 0xFFFFFF, b & 0xFFFFFF,
                            WX + x, WY + y).isLessThanOrEqualTo(1);
            }
        // the window must hold paint, or the comparison says nothing
        assertThat(painted).isGreaterThan(WINDOW * WINDOW / 4);
    }
}
