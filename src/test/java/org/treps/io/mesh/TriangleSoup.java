package org.treps.io.mesh;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Triangles read back from an exported file by readers written here from the formats' specifications
 * (not the writers' code): nine floats a triangle, corners in file order, plus the texture coordinate
 * of every corner where the format has them.
 */
record TriangleSoup(float[] corners, float[] uvs) {
    int triangles() { return corners.length / 9; }

    static TriangleSoup stl(Path file) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        int n = b.getInt(80);
        if (b.capacity() != 84 + 50L * n) throw new IOException("binary STL of " + n + " triangles must be " + (84 + 50L * n) + " bytes, is " + b.capacity());
        float[] c = new float[9 * n];
        for (int t = 0; t < n; t++)
            for (int k = 0; k < 9; k++) c[9 * t + k] = b.getFloat(84 + 50 * t + 12 + 4 * k);
        return new TriangleSoup(c, null);
    }

    static TriangleSoup obj(Path file) throws IOException {
        List<float[]> v = new ArrayList<>(), vt = new ArrayList<>();
        List<Float> c = new ArrayList<>(), uv = new ArrayList<>();
        for (String line : Files.readAllLines(file, StandardCharsets.US_ASCII)) {
            String[] p = line.trim().split("\\s+");
            switch (p[0]) {
                case "v" -> v.add(new float[] {Float.parseFloat(p[1]), Float.parseFloat(p[2]), Float.parseFloat(p[3])});
                case "vt" -> vt.add(new float[] {Float.parseFloat(p[1]), Float.parseFloat(p[2])});
                case "f" -> {
                    if (p.length != 4) throw new IOException("a face of " + (p.length - 1) + " corners: " + line);
                    for (int k = 1; k <= 3; k++) {
                        String[] ref = p[k].split("/");
                        for (float f : v.get(Integer.parseInt(ref[0]) - 1)) c.add(f);
                        if (ref.length < 2 || ref[1].isEmpty()) throw new IOException("a corner without vt: " + line);
                        for (float f : vt.get(Integer.parseInt(ref[1]) - 1)) uv.add(f);
                    }
                }
                default -> { }
            }
        }
        return new TriangleSoup(toArray(c), toArray(uv));
    }

    /** The first (only) primitive of a .glb: POSITION through its indices, TEXCOORD_0 likewise. */
    static TriangleSoup glb(Path file) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        if (b.getInt(0) != 0x46546C67 || b.getInt(4) != 2) throw new IOException("not a glTF 2 binary");
        int jsonLength = b.getInt(12);
        String json = new String(b.array(), 20, jsonLength, StandardCharsets.UTF_8);
        int binStart = 20 + jsonLength + 8;
        List<Map<String, Long>> accessors = objects(json, "accessors"), views = objects(json, "bufferViews");
        long position = attribute(json, "POSITION"), texcoord = attribute(json, "TEXCOORD_0"), indices = attribute(json, "indices");
        float[] pos = floats(b, binStart, accessors.get((int) position), views, 3);
        float[] tex = floats(b, binStart, accessors.get((int) texcoord), views, 2);
        Map<String, Long> ia = accessors.get((int) indices);
        Map<String, Long> iv = views.get(ia.get("bufferView").intValue());
        int count = ia.get("count").intValue();
        float[] c = new float[3 * count], uv = new float[2 * count];
        for (int k = 0; k < count; k++) {
            int i = b.getInt(binStart + iv.getOrDefault("byteOffset", 0L).intValue() + 4 * k);
            System.arraycopy(pos, 3 * i, c, 3 * k, 3);
            System.arraycopy(tex, 2 * i, uv, 2 * k, 2);
        }
        return new TriangleSoup(c, uv);
    }

    private static float[] floats(ByteBuffer b, int binStart, Map<String, Long> accessor, List<Map<String, Long>> views, int size) {
        Map<String, Long> view = views.get(accessor.get("bufferView").intValue());
        int start = binStart + view.getOrDefault("byteOffset", 0L).intValue() + accessor.getOrDefault("byteOffset", 0L).intValue();
        float[] out = new float[size * accessor.get("count").intValue()];
        for (int i = 0; i < out.length; i++) out[i] = b.getFloat(start + 4 * i);
        return out;
    }

    private static long attribute(String json, String name) {
        Matcher m = Pattern.compile("\"" + name + "\"\\s*:\\s*(\\d+)").matcher(json);
        if (!m.find()) throw new IllegalStateException("no " + name + " in " + json);
        return Long.parseLong(m.group(1));
    }

    /** The integer fields of each object in the top-level array {@code key} (enough for accessors and buffer views). */
    private static List<Map<String, Long>> objects(String json, String key) {
        int i = json.indexOf('[', json.indexOf("\"" + key + "\""));
        List<Map<String, Long>> out = new ArrayList<>();
        int depth = 0, objectStart = -1;
        for (; i < json.length(); i++) {
            char ch = json.charAt(i);
            if (ch == '[' || ch == '{') {
                depth++;
                if (ch == '{' && depth == 2) objectStart = i;
            } else if (ch == ']' || ch == '}') {
                depth--;
                if (ch == '}' && depth == 1) {
                    Map<String, Long> fields = new HashMap<>();
                    Matcher m = Pattern.compile("\"(\\w+)\"\\s*:\\s*(-?\\d+)(?=[,}\\s])").matcher(json.substring(objectStart, i + 1));
                    while (m.find()) fields.put(m.group(1), Long.parseLong(m.group(2)));
                    out.add(fields);
                }
                if (depth == 0) break;
            }
        }
        return out;
    }

    private static float[] toArray(List<Float> list) {
        float[] a = new float[list.size()];
        for (int i = 0; i < a.length; i++) a[i] = list.get(i);
        return a;
    }
}
