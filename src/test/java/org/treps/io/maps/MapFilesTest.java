package org.treps.io.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.filters.NormalMapFilter;
import org.treps.model.YAxis;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;

class MapFilesTest {
    @TempDir Path dir;

    static HeightMap ramp(int w, int h) {
        HeightMap m = new HeightMap(w, h);
        SplittableRandom r = new SplittableRandom(12);
        for (int i = 0; i < m.data().length; i++) m.data()[i] = (float) r.nextDouble();
        return m;
    }

    @Test
    void sixteen_bit_png_keeps_sixteen_bits() {
        HeightMap m = ramp(37, 21);
        Path f = dir.resolve("h16.png");
        HeightMapFiles.write(m, f, 16);
        assertThat(ImageFiles.readBuffered(f).getType()).isEqualTo(BufferedImage.TYPE_USHORT_GRAY);
        HeightMap back = HeightMapFiles.read(f, 37, 21);
        for (int i = 0; i < m.data().length; i++) assertThat(back.data()[i]).isCloseTo(m.data()[i], within(0.51f / 65535));
    }

    @Test
    void eight_bit_png_jpeg_and_gif_round_trip_within_their_precision() {
        HeightMap m = new HeightMap(16, 8);
        for (int y = 0; y < 8; y++) for (int x = 0; x < 16; x++) m.set(x, y, x / 15f);
        Path png = dir.resolve("h8.png"), jpg = dir.resolve("h.jpg"), gif = dir.resolve("h.gif");
        HeightMapFiles.write(m, png, 8);
        HeightMapFiles.write(m, jpg, 8);
        HeightMapFiles.write(m, gif, 8);
        HeightMap p = HeightMapFiles.read(png, 16, 8), j = HeightMapFiles.read(jpg, 16, 8), g = HeightMapFiles.read(gif, 16, 8);
        for (int i = 0; i < m.data().length; i++) {
            assertThat(p.data()[i]).isCloseTo(m.data()[i], within(0.51f / 255));
            assertThat(j.data()[i]).isCloseTo(m.data()[i], within(0.06f));
            assertThat(g.data()[i]).isCloseTo(m.data()[i], within(0.06f));
        }
    }

    @Test
    void sixteen_bits_need_png() {
        assertThatThrownBy(() -> HeightMapFiles.write(ramp(2, 2), dir.resolve("h.jpg"), 16)).hasMessageContaining("16-bit height maps need PNG");
        assertThatThrownBy(() -> HeightMapFiles.write(ramp(2, 2), dir.resolve("h.tiff"), 8)).hasMessageContaining("name the file .png, .jpg or .gif");
    }

    @Test
    void flat_normals_are_128_128_255_and_the_convention_is_recorded() throws Exception {
        Path gl = dir.resolve("n_normal_gl.png");
        NormalMapFiles.write(NormalMap.flat(4, 3), gl, YAxis.UP);
        for (int p : ImageFiles.read(gl).pixels()) assertThat(p & 0xFFFFFF).isEqualTo(0x8080FF);
        assertThat(NormalMapFiles.recordedConvention(gl)).isEqualTo(YAxis.UP);
        Path dx = dir.resolve("n_normal_dx.png");
        NormalMapFiles.write(NormalMap.flat(4, 3), dx, YAxis.DOWN);
        assertThat(NormalMapFiles.recordedConvention(dx)).isEqualTo(YAxis.DOWN);
        try (Stream<Path> files = Files.list(dir)) {
            assertThat(files.map(f -> f.getFileName().toString())).containsExactlyInAnyOrder("n_normal_gl.png", "n_normal_dx.png");
        }
    }

    @Test
    void directx_flips_green_and_import_flips_it_back() {
        HeightMap slope = new HeightMap(9, 9);
        for (int y = 0; y < 9; y++) for (int x = 0; x < 9; x++) slope.set(x, y, 0.05f * x + 0.03f * y);
        NormalMap n = new NormalMapFilter().normals(slope);
        Path gl = dir.resolve("s_normal_gl.png"), dx = dir.resolve("s_normal_dx.png");
        NormalMapFiles.write(n, gl, YAxis.UP);
        NormalMapFiles.write(n, dx, YAxis.DOWN);
        int g = ImageFiles.read(gl).argb(4, 4), d = ImageFiles.read(dx).argb(4, 4);
        int greenGl = (g >> 8) & 0xFF, greenDx = (d >> 8) & 0xFF;
        assertThat(greenGl).isNotEqualTo(128);
        assertThat(greenGl + greenDx).as("encode(y) + encode(-y)").isBetween(255, 256);
        assertThat(g >> 16 & 0xFF).isEqualTo(d >> 16 & 0xFF);
        for (Path f : new Path[] {gl, dx}) {
            NormalMap back = NormalMapFiles.read(f, 9, 9, YAxis.UP);
            for (int i = 0; i < n.data().length; i++) assertThat(back.data()[i]).as(f.toString()).isCloseTo(n.data()[i], within(0.012f));
        }
    }

    @Test
    void exports_get_the_usual_file_permissions_not_the_temp_file_s() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(dir.getFileSystem().supportedFileAttributeViews().contains("posix"));
        Path plain = Files.createFile(dir.resolve("plain.txt")), normal = dir.resolve("p_normal_gl.png"), chain = dir.resolve("c.xml");
        NormalMapFiles.write(NormalMap.flat(2, 2), normal, YAxis.UP);
        org.treps.io.chain.ChainFiles.write(org.treps.filters.FilterChain.EMPTY, chain);
        assertThat(Files.getPosixFilePermissions(normal)).isEqualTo(Files.getPosixFilePermissions(plain));
        assertThat(Files.getPosixFilePermissions(chain)).isEqualTo(Files.getPosixFilePermissions(plain));
    }

    @Test
    void suggested_names_carry_the_convention() {
        assertThat(NormalMapFiles.suggestName(Path.of("out/painting.png"), YAxis.UP)).isEqualTo(Path.of("out/painting_normal_gl.png"));
        assertThat(NormalMapFiles.suggestName(Path.of("painting"), YAxis.DOWN)).isEqualTo(Path.of("painting_normal_dx.png"));
    }

    @Test
    void exports_never_overwrite_an_input() {
        Path in = dir.resolve("painting.png");
        ImageFiles.writePng(new RgbaImage(3, 3), in);
        assertThatThrownBy(() -> HeightMapFiles.write(ramp(3, 3), in, 8, in)).isInstanceOf(BadInputException.class).hasMessageContaining("refusing to overwrite");
        assertThatThrownBy(() -> NormalMapFiles.write(NormalMap.flat(3, 3), in, YAxis.UP, in)).hasMessageContaining("refusing to overwrite");
    }

    @Test
    void imports_of_the_wrong_size_name_both_sizes() {
        Path f = dir.resolve("small.png");
        HeightMapFiles.write(ramp(8, 6), f, 8);
        assertThatThrownBy(() -> HeightMapFiles.read(f, 10, 6)).isInstanceOf(BadInputException.class)
                .hasMessage(f + ": height map is 8x6 but the painting is 10x6");
        NormalMapFiles.write(NormalMap.flat(8, 6), f, YAxis.UP);
        assertThatThrownBy(() -> NormalMapFiles.read(f, 8, 7, YAxis.UP)).hasMessage(f + ": normal map is 8x6 but the painting is 8x7");
    }

    @Test
    void random_rgb_fails_the_unit_length_check() {
        Path f = dir.resolve("noise.png");
        int[] px = new int[32 * 32];
        SplittableRandom r = new SplittableRandom(3);
        for (int i = 0; i < px.length; i++) px[i] = 0xFF000000 | r.nextInt(0x1000000);
        ImageFiles.writePng(new RgbaImage(32, 32, px), f);
        assertThatThrownBy(() -> NormalMapFiles.read(f, 32, 32, YAxis.UP)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("not a normal map").hasMessageContaining("unit-length check failed");
    }

    @Test
    void inward_vectors_fail_the_direction_check() {
        Path f = dir.resolve("inward.png");
        int[] px = new int[16];
        java.util.Arrays.fill(px, 0xFF808000); // (0, 0, -1): unit length, but into the canvas
        ImageFiles.writePng(new RgbaImage(4, 4, px), f);
        assertThatThrownBy(() -> NormalMapFiles.read(f, 4, 4, YAxis.UP)).hasMessageContaining("direction check failed");
    }
}
