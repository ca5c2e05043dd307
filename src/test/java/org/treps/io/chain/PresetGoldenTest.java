package org.treps.io.chain;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.SyntheticPaintings;
import org.treps.model.YAxis;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.StrokeCursor;

/**
 * The four presets on the small synthetic stroke painting, read from a stroke folder, against stored 16-bit height and RGB normal
 * images. Tolerance is graded: every pixel within a loose bound, almost all within a tight one (so a
 * last-bit difference in exp() on another CPU passes, a changed formula does not). On failure the
 * expected, actual and diff images go to target/golden-failures/. Regenerate with
 * {@code -Dtreps.golden.update=true} after a deliberate change, and look at the pictures.
 */
class PresetGoldenTest {
    static final Path GOLDEN = Path.of("src/test/resources/golden");
    static final Path FAILURES = Path.of("target/golden-failures");
    /** Height, in 16-bit steps: all pixels within LOOSE, all but 0.5% within TIGHT. */
    static final int HEIGHT_LOOSE = 512, HEIGHT_TIGHT = 64;
    /** Normal channels, in 8-bit steps. */
    static final int NORMAL_LOOSE = 3, NORMAL_TIGHT = 1;
    static final double TIGHT_SHARE = 0.995;

    @TempDir static Path strokeFiles;
    private static Painting small;

    /** The small synthetic painting written as a stroke folder and read back through the stroke-file reader. */
    @BeforeAll
    static void writeStrokeFolder() {
        Painting p = SyntheticPaintings.small();
        Path folder = strokeFiles.resolve("small");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, p.width(), p.height()); StrokeCursor c = p.strokes()) {
            w.colourImage(p.colour());
            w.atlasPage(0, SyntheticPaintings.atlasPage(24, 2010));
            while (c.hasNext()) w.stroke(c.next());
        }
        small = PaintingFiles.open(folder);
    }

    @ParameterizedTest
    @ValueSource(strings = {"standard", "simple", "fast", "complex"})
    void preset_matches_its_golden_images(String preset) throws Exception {
        Surface s = SurfaceBuilder.build(small, ChainPresets.load(preset), BuildOptions.defaults().withThreads(2));
        Path actualDir = Files.createDirectories(Path.of("target/golden-actual"));
        Path heightActual = actualDir.resolve(preset + "_height.png"), normalActual = actualDir.resolve(preset + "_normal_gl.png");
        HeightMapFiles.write(s.heightMap(), heightActual, 16);
        NormalMapFiles.write(s.normalMap(), normalActual, YAxis.UP);
        if (Boolean.getBoolean("treps.golden.update")) {
            Files.createDirectories(GOLDEN);
            Files.copy(heightActual, GOLDEN.resolve(preset + "_height.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            Files.copy(normalActual, GOLDEN.resolve(preset + "_normal_gl.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
        compare(preset + "_height", GOLDEN.resolve(preset + "_height.png"), heightActual, true);
        compare(preset + "_normal_gl", GOLDEN.resolve(preset + "_normal_gl.png"), normalActual, false);
    }

    private static void compare(String name, Path expectedFile, Path actualFile, boolean height) throws Exception {
        assertThat(expectedFile).as("golden image; create it with -Dtreps.golden.update=true").exists();
        BufferedImage e = ImageFiles.readBuffered(expectedFile), a = ImageFiles.readBuffered(actualFile);
        assertThat(a.getWidth()).isEqualTo(e.getWidth());
        assertThat(a.getHeight()).isEqualTo(e.getHeight());
        int w = e.getWidth(), h = e.getHeight(), bands = height ? 1 : 3;
        int loose = height ? HEIGHT_LOOSE : NORMAL_LOOSE, tight = height ? HEIGHT_TIGHT : NORMAL_TIGHT;
        int[] diff = new int[w * h];
        int worst = 0;
        long overTight = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int d = 0;
                for (int b = 0; b < bands; b++) d = Math.max(d, Math.abs(sample(e, x, y, b, height) - sample(a, x, y, b, height)));
                diff[y * w + x] = d;
                worst = Math.max(worst, d);
                if (d > tight) overTight++;
            }
        double tightShare = 1 - (double) overTight / (w * h);
        boolean ok = worst <= loose && tightShare >= TIGHT_SHARE;
        if (!ok) writeFailure(name, expectedFile, actualFile, diff, w, h, loose);
        assertThat(ok).as(String.format(Locale.ROOT, "%s: worst difference %d (allowed %d), %.2f%% within %d (need %.1f%%); see %s",
                name, worst, loose, 100 * tightShare, tight, 100 * TIGHT_SHARE, FAILURES.toAbsolutePath())).isTrue();
    }

    private static int sample(BufferedImage img, int x, int y, int band, boolean height) {
        if (height) return img.getRaster().getSample(x, y, 0);
        return (img.getRGB(x, y) >> (16 - 8 * band)) & 0xFF;
    }

    private static void writeFailure(String name, Path expected, Path actual, int[] diff, int w, int h, int loose) throws Exception {
        Files.createDirectories(FAILURES);
        Files.copy(expected, FAILURES.resolve(name + "_expected.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.copy(actual, FAILURES.resolve(name + "_actual.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) {
            int v = Math.min(255, diff[i] * 255 / Math.max(1, loose));
            px[i] = 0xFF000000 | v << 16 | (diff[i] > loose ? 0 : v / 2) << 8;
        }
        ImageFiles.writePng(new RgbaImage(w, h, px), FAILURES.resolve(name + "_diff.png"));
    }
}
