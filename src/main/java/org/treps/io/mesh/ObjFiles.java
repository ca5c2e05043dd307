package org.treps.io.mesh;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.treps.mesh.CanvasMesh;

/**
 * Wavefront OBJ with its material: NAME.obj (v, vt, vn, one usemtl), NAME.mtl naming the colour image
 * (map_Kd) and the normal map twice, as {@code norm} (the MTL extension most readers take for a normal
 * map) and {@code map_Bump} (the only one Blender 3.4 reads), all by relative path.
 */
final class ObjFiles {
    static final String MATERIAL = "canvas";

    private ObjFiles() {}

    static void writeObj(CanvasMesh mesh, String name, Path obj) throws IOException {
        try (Writer out = new BufferedWriter(Files.newBufferedWriter(obj, StandardCharsets.US_ASCII), 1 << 16)) {
            out.write("# TRePS canvas " + name + ": millimetres, X right, Y up the image, Z up out of the canvas\n");
            out.write("mtllib " + name + ".mtl\n");
            out.write("o " + name + "\n");
            List<CanvasMesh.Part> parts = mesh.parts();
            for (CanvasMesh.Part p : parts) {
                float[] v = p.positions();
                for (int i = 0; i < v.length; i += 3) out.write("v " + num(v[i]) + " " + num(v[i + 1]) + " " + num(v[i + 2]) + "\n");
            }
            for (CanvasMesh.Part p : parts) {
                float[] t = p.uvs();
                for (int i = 0; i < t.length; i += 2) out.write("vt " + num(t[i]) + " " + num(t[i + 1]) + "\n");
            }
            for (CanvasMesh.Part p : parts) {
                float[] n = p.normals();
                for (int i = 0; i < n.length; i += 3) out.write("vn " + num(n[i]) + " " + num(n[i + 1]) + " " + num(n[i + 2]) + "\n");
            }
            out.write("usemtl " + MATERIAL + "\n");
            int base = 1;
            for (CanvasMesh.Part p : parts) {
                out.write("g " + p.name() + "\n");
                int[] t = p.triangles();
                StringBuilder line = new StringBuilder(64);
                for (int i = 0; i < t.length; i += 3) {
                    line.setLength(0);
                    line.append('f');
                    for (int k = 0; k < 3; k++) {
                        int v = base + t[i + k];
                        line.append(' ').append(v).append('/').append(v).append('/').append(v);
                    }
                    out.write(line.append('\n').toString());
                }
                base += p.vertexCount();
            }
        }
    }

    static void writeMtl(String name, String colourFile, String normalFile, Path mtl) throws IOException {
        String text = "# TRePS canvas " + name + "\n"
                + "newmtl " + MATERIAL + "\n"
                + "Ka 1 1 1\nKd 1 1 1\nKs 0.2 0.2 0.2\nNs 32\nd 1\nillum 2\n"
                + "map_Kd " + colourFile + "\n"
                + "norm " + normalFile + "\n"
                + "map_Bump " + normalFile + "\n";
        Files.writeString(mtl, text, StandardCharsets.US_ASCII);
    }

    /** Shortest text that reads back as the same float. */
    private static String num(float f) {
        if (f == (long) f) return Long.toString((long) f);
        return Float.toString(f).toLowerCase(Locale.ROOT);
    }
}
