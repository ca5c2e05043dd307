package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.filters.NormalMapFilter;
import org.treps.model.HeightMap;
import org.treps.model.RgbaImage;

/** The relief options end to end: build --ao, render --height --depth --shadows --light-size --eye, and their errors. */
class ReliefCommandTest {
    @TempDir Path dir;

    /** A white canvas with a wall, written as colour, 16-bit height and normal PNGs at depth 8. */
    private Path[] wallMaps() {
        int w = 120, h = 40;
        HeightMap wall = new HeightMap(w, h);
        for (int y = 0; y < h; y++) for (int x = 30; x < 36; x++) wall.set(x, y, 1);
        RgbaImage white = new RgbaImage(w, h);
        java.util.Arrays.fill(white.pixels(), 0xffffffff);
        Path colour = dir.resolve("c.png"), height = dir.resolve("h.png"), normal = dir.resolve("n.png");
        ImageFiles.writePng(white, colour);
        HeightMapFiles.write(wall, height, 16);
        NormalMapFiles.write(new NormalMapFilter().normals(wall), normal, org.treps.model.YAxis.UP);
        return new Path[] {colour, height, normal};
    }

    private static double brightness(RgbaImage image, int x) {
        return ImageComparisonLike.column(image, x);
    }

    @Test void renderCastsTheWallsShadowUnlessToldNot() {
        Path[] m = wallMaps();
        Path on = dir.resolve("on.png"), off = dir.resolve("off.png"), wide = dir.resolve("wide.png");
        String[] common = {"render", "--colour", m[0].toString(), "--height", m[1].toString(), "--normal", m[2].toString(),
                "--light", "-0.5,0.5,0.2", "--specular", "0"};
        assertThat(Cli.run(concat(common, "--out", on.toString())).code()).isEqualTo(Main.OK);
        assertThat(Cli.run(concat(common, "--shadows", "off", "--out", off.toString())).code()).isEqualTo(Main.OK);
        assertThat(Cli.run(concat(common, "--light-size", "0.3", "--depth", "4", "--out", wide.toString())).code()).isEqualTo(Main.OK);
        RgbaImage shadowed = ImageFiles.read(on), lit = ImageFiles.read(off), soft = ImageFiles.read(wide);
        assertThat(brightness(shadowed, 45)).isLessThan(brightness(lit, 45) - 20);
        // half the depth: the shadow ends sooner, so 30 px behind the wall is lit again
        assertThat(brightness(soft, 66)).isGreaterThan(brightness(shadowed, 66) + 10);
    }

    @Test void renderWithAnEyeShiftsRaisedPaint() {
        Path[] m = wallMaps();
        Path left = dir.resolve("left.png"), straight = dir.resolve("straight.png");
        String[] common = {"render", "--colour", m[0].toString(), "--height", m[1].toString(), "--normal", m[2].toString(),
                "--light", "0.5,0.5,2", "--shadows", "off", "--specular", "0", "--depth", "16"};
        assertThat(Cli.run(concat(common, "--out", straight.toString())).code()).isEqualTo(Main.OK);
        assertThat(Cli.run(concat(common, "--eye", "-1,0.5,1", "--out", left.toString())).code()).isEqualTo(Main.OK);
        assertThat(ImageFiles.read(left)).isNotEqualTo(ImageFiles.read(straight));
    }

    @Test void badReliefOptionsSayWhatIsWrong() {
        Path[] m = wallMaps();
        Path out = dir.resolve("x.png");
        Cli r = Cli.run("render", "--colour", m[0].toString(), "--normal", m[2].toString(), "--eye", "0,0,1", "--out", out.toString());
        assertThat(r.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.err()).contains("--eye needs a height map");
        r = Cli.run("render", "--colour", m[0].toString(), "--height", m[1].toString(), "--normal", m[2].toString(), "--shadows", "maybe", "--out", out.toString());
        assertThat(r.code()).isEqualTo(Main.BAD_INPUT);
        assertThat(r.err()).contains("--shadows 'maybe'");
        r = Cli.run("render", "--colour", m[0].toString(), "--height", m[0].toString() + ".missing", "--normal", m[2].toString(), "--out", out.toString());
        assertThat(r.code()).isEqualTo(Main.BAD_INPUT);
    }

    @Test void buildWritesAnOcclusionMap() throws IOException {
        int w = 64, h = 64;
        RgbaImage image = new RgbaImage(w, h);
        // a dark square in a light field: the grayscale start height makes a pit
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++)
            image.pixels()[y * w + x] = x >= 20 && x < 44 && y >= 20 && y < 44 ? 0xff000000 : 0xffffffff;
        Path painting = dir.resolve("pit.png"), ao = dir.resolve("ao.png");
        ImageFiles.writePng(image, painting);
        Cli r = Cli.run("build", painting.toString(), "--chain", "simple", "--ao", ao.toString(), "--bits", "16");
        assertThat(r.code()).as(r.err()).isEqualTo(Main.OK);
        assertThat(r.out()).contains("occlusion map: ");
        HeightMap read = HeightMapFiles.read(ao, w, h);
        assertThat(read.get(32, 32)).isLessThan(read.get(5, 5));
        assertThat(read.get(21, 21)).isLessThan(read.get(32, 32));
        assertThat(javax.imageio.ImageIO.read(ao.toFile()).getColorModel().getPixelSize()).isEqualTo(16);
    }

    private static String[] concat(String[] a, String... b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    /** Mean brightness of one column, rows 10..30. */
    private static final class ImageComparisonLike {
        static double column(RgbaImage image, int x) {
            double sum = 0;
            for (int y = 10; y < 30; y++) {
                int p = image.argb(x, y);
                sum += ((p >> 16 & 0xff) + (p >> 8 & 0xff) + (p & 0xff)) / 3.0;
            }
            return sum / 20;
        }
    }
}
