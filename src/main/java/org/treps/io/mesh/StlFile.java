package org.treps.io.mesh;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.IntStream;
import org.treps.mesh.CanvasMesh;

/** Binary STL: an 80-byte header, the triangle count, then per triangle its facet normal, three corners and a zero attribute word. */
final class StlFile {
    /** Triangles a block: 50 bytes each, so a block is about 1 MB; blocks are filled on all cores and written in order. */
    private static final int BLOCK = 20_000;

    private StlFile() {}

    static void write(CanvasMesh mesh, String name, Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file)) {
            byte[] header = new byte[84];
            byte[] text = ("TRePS canvas " + name + ", mm, Z up").getBytes(StandardCharsets.US_ASCII);
            // a header must not start with "solid", or readers take the file for ASCII STL
            System.arraycopy(text, 0, header, 0, Math.min(text.length, 80));
            putInt(header, 80, mesh.triangleCount());
            out.write(header);
            for (CanvasMesh.Part part : mesh.parts()) {
                int n = part.triangleCount(), blocks = (n + BLOCK - 1) / BLOCK;
                // two blocks at a time in flight: a 4096² mesh of millions of triangles never sits whole in memory twice
                for (int b0 = 0; b0 < blocks; b0 += 2) {
                    int first = b0, last = Math.min(blocks, b0 + 2);
                    byte[][] filled = IntStream.range(first, last).parallel()
                            .mapToObj(b -> records(part, b * BLOCK, Math.min(n, (b + 1) * BLOCK))).toArray(byte[][]::new);
                    for (byte[] block : filled) out.write(block);
                }
            }
        }
    }

    /** The 50-byte records of triangles {@code from} to {@code to} of {@code part}, little-endian, written byte by byte (no ByteBuffer: C1, which runs mesh, does not inline its calls). */
    private static byte[] records(CanvasMesh.Part part, int from, int to) {
        float[] p = part.positions();
        int[] t = part.triangles();
        byte[] out = new byte[50 * (to - from)];
        int o = 0;
        for (int k = from; k < to; k++, o += 50) {
            int a = 3 * t[3 * k], c1 = 3 * t[3 * k + 1], c2 = 3 * t[3 * k + 2];
            double ux = p[c1] - p[a], uy = p[c1 + 1] - p[a + 1], uz = p[c1 + 2] - p[a + 2];
            double vx = p[c2] - p[a], vy = p[c2 + 1] - p[a + 1], vz = p[c2 + 2] - p[a + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (len > 0) {
                nx /= len;
                ny /= len;
                nz /= len;
            }
            putFloat(out, o, (float) nx);
            putFloat(out, o + 4, (float) ny);
            putFloat(out, o + 8, (float) nz);
            putCorner(out, o + 12, p, a);
            putCorner(out, o + 24, p, c1);
            putCorner(out, o + 36, p, c2);
            // the attribute word stays 0
        }
        return out;
    }

    private static void putCorner(byte[] out, int o, float[] p, int v) {
        putFloat(out, o, p[v]);
        putFloat(out, o + 4, p[v + 1]);
        putFloat(out, o + 8, p[v + 2]);
    }

    private static void putFloat(byte[] out, int o, float f) {
        putInt(out, o, Float.floatToRawIntBits(f));
    }

    private static void putInt(byte[] out, int o, int v) {
        out[o] = (byte) v;
        out[o + 1] = (byte) (v >>> 8);
        out[o + 2] = (byte) (v >>> 16);
        out[o + 3] = (byte) (v >>> 24);
    }
}
