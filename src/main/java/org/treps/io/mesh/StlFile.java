package org.treps.io.mesh;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.mesh.CanvasMesh;

/** Binary STL: an 80-byte header, the triangle count, then per triangle its facet normal, three corners and a zero attribute word. */
final class StlFile {
    private StlFile() {}

    static void write(CanvasMesh mesh, String name, Path file) throws IOException {
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            byte[] header = new byte[80];
            byte[] text = ("TRePS canvas " + name + ", mm, Z up").getBytes(StandardCharsets.US_ASCII);
            // a header must not start with "solid", or readers take the file for ASCII STL
            System.arraycopy(text, 0, header, 0, Math.min(text.length, 80));
            out.write(header);
            ByteBuffer b = ByteBuffer.allocate(50).order(ByteOrder.LITTLE_ENDIAN);
            b.putInt(0, mesh.triangleCount());
            out.write(b.array(), 0, 4);
            for (CanvasMesh.Part part : mesh.parts()) {
                float[] p = part.positions();
                int[] t = part.triangles();
                for (int i = 0; i < t.length; i += 3) {
                    b.clear();
                    int a = 3 * t[i], c1 = 3 * t[i + 1], c2 = 3 * t[i + 2];
                    double ux = p[c1] - p[a], uy = p[c1 + 1] - p[a + 1], uz = p[c1 + 2] - p[a + 2];
                    double vx = p[c2] - p[a], vy = p[c2 + 1] - p[a + 1], vz = p[c2 + 2] - p[a + 2];
                    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
                    double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                    if (len > 0) {
                        nx /= len;
                        ny /= len;
                        nz /= len;
                    }
                    b.putFloat((float) nx).putFloat((float) ny).putFloat((float) nz);
                    for (int corner : new int[] {a, c1, c2}) b.putFloat(p[corner]).putFloat(p[corner + 1]).putFloat(p[corner + 2]);
                    b.putShort((short) 0);
                    out.write(b.array(), 0, 50);
                }
            }
        }
    }
}
