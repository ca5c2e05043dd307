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
            // two blocks filled at a time, on both cores, into the same two buffers throughout: a 4096² mesh of millions of
            // triangles never sits whole in memory twice, and the sample's 44 MB are not 44 fresh megabytes to zero and map
            int most = 0;
            for (CanvasMesh.Part part : mesh.parts()) most = Math.max(most, part.triangleCount());
            int size = 50 * Math.min(BLOCK, most);
            byte[][] blocks = {new byte[size], new byte[size]};
            for (CanvasMesh.Part part : mesh.parts()) {
                int n = part.triangleCount(), count = (n + BLOCK - 1) / BLOCK;
                for (int b0 = 0; b0 < count; b0 += 2) {
                    int first = b0, last = Math.min(count, b0 + 2);
                    IntStream.range(first, last).parallel().forEach(b -> records(part, b * BLOCK, Math.min(n, (b + 1) * BLOCK), blocks[b - first]));
                    for (int b = first; b < last; b++) out.write(blocks[b - first], 0, 50 * (Math.min(n, (b + 1) * BLOCK) - b * BLOCK));
                }
            }
        }
    }

    /** Lays the 50-byte records of triangles {@code from} to {@code to} of {@code part} from the start of {@code out}, little-endian, written byte by byte (no ByteBuffer: C1, which runs mesh, does not inline its calls). */
    private static void records(CanvasMesh.Part part, int from, int to, byte[] out) {
        float[] p = part.positions();
        int[] t = part.triangles();
        // a record's twelve floats as bits, then laid out in one loop: no calls per float (C1 inlines none of the helpers it would need)
        int[] bits = new int[12];
        int o = 0;
        for (int k = from; k < to; k++) {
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
            bits[0] = Float.floatToRawIntBits((float) nx);
            bits[1] = Float.floatToRawIntBits((float) ny);
            bits[2] = Float.floatToRawIntBits((float) nz);
            bits[3] = Float.floatToRawIntBits(p[a]);
            bits[4] = Float.floatToRawIntBits(p[a + 1]);
            bits[5] = Float.floatToRawIntBits(p[a + 2]);
            bits[6] = Float.floatToRawIntBits(p[c1]);
            bits[7] = Float.floatToRawIntBits(p[c1 + 1]);
            bits[8] = Float.floatToRawIntBits(p[c1 + 2]);
            bits[9] = Float.floatToRawIntBits(p[c2]);
            bits[10] = Float.floatToRawIntBits(p[c2 + 1]);
            bits[11] = Float.floatToRawIntBits(p[c2 + 2]);
            for (int q = 0; q < 12; q++, o += 4) {
                int v = bits[q];
                out[o] = (byte) v;
                out[o + 1] = (byte) (v >>> 8);
                out[o + 2] = (byte) (v >>> 16);
                out[o + 3] = (byte) (v >>> 24);
            }
            out[o++] = 0;   // the attribute word
            out[o++] = 0;
        }
    }

    private static void putInt(byte[] out, int o, int v) {
        out[o] = (byte) v;
        out[o + 1] = (byte) (v >>> 8);
        out[o + 2] = (byte) (v >>> 16);
        out[o + 3] = (byte) (v >>> 24);
    }
}
