package org.treps.io.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.compose.Surface;
import org.treps.compose.Timings;
import org.treps.filters.NormalMapFilter;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/** The normal map encoded beside the height map's write: the same bytes, and nothing left behind when the height map fails. */
class NormalMapEncodeAheadTest {
    @TempDir Path dir;

    private static NormalMap normals() {
        return new NormalMapFilter().normals(MapFilesTest.ramp(301, 117));
    }

    @Test
    void encoded_ahead_the_file_is_byte_for_byte_the_plain_write() throws Exception {
        NormalMap n = normals();
        for (int bits : new int[] {8, 16})
            for (YAxis y : YAxis.values()) {
                Path plain = dir.resolve("plain" + bits + y + ".png"), ahead = dir.resolve("ahead" + bits + y + ".png");
                NormalMapFiles.write(n, plain, y, bits);
                NormalMapFiles.encodeAhead(n, ahead, y, bits).write();
                assertThat(Files.readAllBytes(ahead)).as(bits + "-bit, " + y).isEqualTo(Files.readAllBytes(plain));
            }
    }

    @Test
    void a_target_it_cannot_encode_ahead_gets_the_plain_writes_error() {
        NormalMap n = normals();
        Path jpeg = dir.resolve("n.jpg");
        assertThatThrownBy(() -> NormalMapFiles.encodeAhead(n, jpeg, YAxis.UP, 16).write())
                .isInstanceOf(BadInputException.class).hasMessageContaining("16-bit normal maps need PNG");
        assertThat(jpeg).doesNotExist();
    }

    @Test
    void an_input_is_refused_after_the_encode_as_before() throws Exception {
        Path input = dir.resolve("in_normal_gl.png");
        Files.write(input, new byte[] {1, 2, 3});
        assertThatThrownBy(() -> NormalMapFiles.encodeAhead(normals(), input, YAxis.UP, 8, input).write())
                .isInstanceOf(BadInputException.class).hasMessageContaining("refusing to overwrite an input");
        assertThat(Files.readAllBytes(input)).containsExactly(1, 2, 3);
    }

    @Test
    void when_the_height_map_fails_no_normal_map_is_written() {
        HeightMap h = MapFilesTest.ramp(301, 117);
        Surface s = new Surface(h, new NormalMapFilter().normals(h), YAxis.UP, new Timings(List.of(), 0));
        Path height = dir.resolve("p_height.png");
        // the height map's name is an input: refused, and the normal map, encoded meanwhile, is dropped
        assertThatThrownBy(() -> SurfaceFiles.write(s, dir, "p", 8, YAxis.UP, height))
                .isInstanceOf(BadInputException.class).hasMessageContaining("p_height.png");
        assertThat(dir.resolve("p_normal_gl.png")).doesNotExist();
        assertThat(dir.toFile().list()).isEmpty();
    }

    @Test
    void both_maps_of_surface_files_equal_the_plain_writes() throws Exception {
        HeightMap h = MapFilesTest.ramp(301, 117);
        NormalMap n = new NormalMapFilter().normals(h);
        Path out = Files.createDirectory(dir.resolve("out"));
        SurfaceFiles.write(new Surface(h, n, YAxis.DOWN, new Timings(List.of(), 0)), out, "p", 16, null);
        Path plainHeight = dir.resolve("h.png"), plainNormal = dir.resolve("n.png");
        HeightMapFiles.write(h, plainHeight, 16);
        NormalMapFiles.write(n, plainNormal, YAxis.DOWN, 16);
        assertThat(Files.readAllBytes(out.resolve("p_height.png"))).isEqualTo(Files.readAllBytes(plainHeight));
        assertThat(Files.readAllBytes(out.resolve("p_normal_dx.png"))).isEqualTo(Files.readAllBytes(plainNormal));
    }
}
