package org.treps.io.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.mesh.CanvasMesh;
import org.treps.mesh.GreedyTriangulator;
import org.treps.mesh.MeshSize;
import org.treps.model.HeightMap;

/** {@link StlFile}'s blocks, laid by hand on both cores into two reused buffers, against a plain ByteBuffer writer, byte for byte. */
class StlFileTest {
    @TempDir Path dir;

    @Test void a_mesh_of_several_blocks_is_written_as_a_plain_writer_writes_it() throws IOException {
        // seeded noise at error 0: some 87,000 top triangles, over four blocks of 20,000 and a part block, then walls and bottom
        Random rnd = new Random(37);
        HeightMap map = new HeightMap(220, 200);
        for (int i = 0; i < map.data().length; i++) map.data()[i] = rnd.nextFloat();
        CanvasMesh mesh = CanvasMesh.of(GreedyTriangulator.triangulate(map, 0, Integer.MAX_VALUE), new MeshSize(100, 2, 1.5));
        assertThat(mesh.top().triangleCount()).isGreaterThan(4 * 20_000);
        Path file = dir.resolve("noise.stl");
        StlFile.write(mesh, "noise", file);
        assertThat(Files.readAllBytes(file)).isEqualTo(plain(mesh, "noise"));
    }

    @Test void a_two_triangle_top_is_written_as_a_plain_writer_writes_it() throws IOException {
        CanvasMesh mesh = CanvasMesh.of(GreedyTriangulator.triangulate(new HeightMap(30, 20), 0.01, Integer.MAX_VALUE), new MeshSize(30, 1, 1));
        Path file = dir.resolve("flat.stl");
        StlFile.write(mesh, "flat", file);
        assertThat(Files.readAllBytes(file)).isEqualTo(plain(mesh, "flat"));
    }

    /** Binary STL as the format describes it: header, count, then per triangle its unit normal (from the corners, in double), corners, a zero word. */
    private static byte[] plain(CanvasMesh mesh, String name) {
        ByteBuffer b = ByteBuffer.allocate(84 + 50 * mesh.triangleCount()).order(ByteOrder.LITTLE_ENDIAN);
        byte[] text = ("TRePS canvas " + name + ", mm, Z up").getBytes(StandardCharsets.US_ASCII);
        b.put(text, 0, Math.min(80, text.length)).position(80);
        b.putInt(mesh.triangleCount());
        for (CanvasMesh.Part part : mesh.parts()) {
            float[] p = part.positions();
            int[] t = part.triangles();
            for (int k = 0; k < t.length; k += 3) {
                int a = 3 * t[k], c = 3 * t[k + 1], d = 3 * t[k + 2];
                double ux = p[c] - p[a], uy = p[c + 1] - p[a + 1], uz = p[c + 2] - p[a + 2];
                double vx = p[d] - p[a], vy = p[d + 1] - p[a + 1], vz = p[d + 2] - p[a + 2];
                double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (len > 0) {
                    nx /= len;
                    ny /= len;
                    nz /= len;
                }
                b.putFloat((float) nx).putFloat((float) ny).putFloat((float) nz);
                for (int v : new int[] {a, c, d}) b.putFloat(p[v]).putFloat(p[v + 1]).putFloat(p[v + 2]);
                b.putShort((short) 0);
            }
        }
        return b.array();
    }
}
