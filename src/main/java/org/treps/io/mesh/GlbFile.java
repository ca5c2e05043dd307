package org.treps.io.mesh;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.treps.io.Json;
import org.treps.mesh.CanvasMesh;

/**
 * Binary glTF 2.0 (.glb): one mesh of one primitive (all parts), POSITION in the STL's millimetres and
 * Z-up axes with no node transform, NORMAL, TEXCOORD_0 (v down, as glTF counts it), 32-bit indices, and a
 * material whose baseColorTexture is the colour image and normalTexture the normal map (green up), both
 * PNGs inside the binary chunk. With a {@link MeshMaterial} the material also gets the occlusion and the paint's
 * roughness (one texture: occlusion in red, roughness in green, metallic 0 in blue, as glTF lets the two share it)
 * and, for a varnish, KHR_materials_clearcoat.
 */
final class GlbFile {
    private static final int GLB_MAGIC = 0x46546C67, JSON_CHUNK = 0x4E4F534A, BIN_CHUNK = 0x004E4942;
    private static final int FLOAT = 5126, UNSIGNED_INT = 5125, ARRAY_BUFFER = 34962, ELEMENT_ARRAY_BUFFER = 34963;

    private GlbFile() {}

    /** @param material the occlusion, roughness and coat, or null for a fixed roughness of 0.8 and no coat; {@code ormPng} its texture */
    static void write(CanvasMesh mesh, String name, byte[] colourPng, byte[] normalPng, MeshMaterial material, byte[] ormPng, Path file) throws IOException {
        int vertices = 0, indices = 0;
        for (CanvasMesh.Part p : mesh.parts()) {
            vertices += p.vertexCount();
            indices += p.triangles().length;
        }
        ByteBuffer pos = floats(3 * vertices), nrm = floats(3 * vertices), uv = floats(2 * vertices), tan = floats(4 * vertices);
        ByteBuffer idx = ByteBuffer.allocate(4 * indices).order(ByteOrder.LITTLE_ENDIAN);
        float[] min = {Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE}, max = {-Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        int base = 0;
        for (CanvasMesh.Part p : mesh.parts()) {
            float[] v = p.positions(), n = p.normals(), t = p.uvs();
            for (int i = 0; i < v.length; i++) {
                pos.putFloat(v[i]);
                min[i % 3] = Math.min(min[i % 3], v[i]);
                max[i % 3] = Math.max(max[i % 3], v[i]);
            }
            for (float f : n) nrm.putFloat(f);
            for (int i = 0; i < n.length; i += 3) tangent(n[i], n[i + 1], n[i + 2], tan);
            for (int i = 0; i < t.length; i += 2) uv.putFloat(t[i]).putFloat(1 - t[i + 1]);
            for (int k : p.triangles()) idx.putInt(base + k);
            base += p.vertexCount();
        }

        Bin bin = new Bin();
        int vPos = bin.add(pos.array(), ARRAY_BUFFER), vNrm = bin.add(nrm.array(), ARRAY_BUFFER), vUv = bin.add(uv.array(), ARRAY_BUFFER);
        int vTan = bin.add(tan.array(), ARRAY_BUFFER);
        int vIdx = bin.add(idx.array(), ELEMENT_ARRAY_BUFFER), vColour = bin.add(colourPng, 0), vNormal = bin.add(normalPng, 0);
        int vOrm = material == null ? -1 : bin.add(ormPng, 0);
        Map<String, Object> pbr = Json.object("baseColorTexture", Json.object("index", 0), "metallicFactor", 0.0, "roughnessFactor", 0.8);
        Map<String, Object> canvas = Json.object("name", "canvas", "pbrMetallicRoughness", pbr, "normalTexture", Json.object("index", 1));
        List<Object> textures = new ArrayList<>(List.of(Json.object("sampler", 0, "source", 0), Json.object("sampler", 0, "source", 1)));
        List<Object> images = new ArrayList<>(List.of(Json.object("name", "colour", "bufferView", vColour, "mimeType", "image/png"),
                Json.object("name", "normal", "bufferView", vNormal, "mimeType", "image/png")));
        boolean coat = material != null && material.varnish() > 0;
        if (material != null) {
            pbr.put("roughnessFactor", 1.0);   // the texture holds the roughness itself
            pbr.put("metallicRoughnessTexture", Json.object("index", 2));
            canvas.put("occlusionTexture", Json.object("index", 2));
            textures.add(Json.object("sampler", 0, "source", 2));
            images.add(Json.object("name", "occlusion-roughness-metallic", "bufferView", vOrm, "mimeType", "image/png"));
            if (coat) canvas.put("extensions", Json.object("KHR_materials_clearcoat",
                    Json.object("clearcoatFactor", material.varnish(), "clearcoatRoughnessFactor", material.clearcoatRoughness())));
        }

        Map<String, Object> root = Json.object(
                "asset", Json.object("version", "2.0", "generator", "TRePS"),
                "scene", 0,
                "scenes", List.of(Json.object("nodes", List.of(0))),
                "nodes", List.of(Json.object("name", name, "mesh", 0)),
                "meshes", List.of(Json.object("name", name, "primitives", List.of(Json.object(
                        "attributes", Json.object("POSITION", 0, "NORMAL", 1, "TEXCOORD_0", 2, "TANGENT", 4),
                        "indices", 3, "material", 0, "mode", 4)))),
                "materials", List.of(canvas),
                "samplers", List.of(Json.object("magFilter", 9729, "minFilter", 9987, "wrapS", 33071, "wrapT", 33071)),
                "textures", textures,
                "images", images,
                // min and max are the floats' exact values (Json writes a float as its double), so the validator's
                // check against the data matches bit for bit
                "accessors", List.of(accessor(vPos, FLOAT, vertices, "VEC3", min, max), accessor(vNrm, FLOAT, vertices, "VEC3", null, null),
                        accessor(vUv, FLOAT, vertices, "VEC2", null, null), accessor(vIdx, UNSIGNED_INT, indices, "SCALAR", null, null),
                        accessor(vTan, FLOAT, vertices, "VEC4", null, null)),
                "bufferViews", bin.views,
                "buffers", List.of(Json.object("byteLength", bin.length())));
        if (coat) root.put("extensionsUsed", List.of("KHR_materials_clearcoat"));
        String json = Json.writeCompact(root);

        byte[] jsonBytes = pad(json.getBytes(StandardCharsets.UTF_8), (byte) ' ');
        byte[] binBytes = pad(bin.bytes(), (byte) 0);
        try (OutputStream out = Files.newOutputStream(file)) {
            ByteBuffer header = ByteBuffer.allocate(12).order(ByteOrder.LITTLE_ENDIAN);
            header.putInt(GLB_MAGIC).putInt(2).putInt(12 + 8 + jsonBytes.length + 8 + binBytes.length);
            out.write(header.array());
            out.write(chunkHeader(jsonBytes.length, JSON_CHUNK));
            out.write(jsonBytes);
            out.write(chunkHeader(binBytes.length, BIN_CHUNK));
            out.write(binBytes);
        }
    }

    /**
     * The tangent glTF wants beside a normal texture (without it viewers make their own, which the validator warns is
     * not portable): the direction of +u (the mesh's +x, the image's right) made orthogonal to the normal, or +y where
     * the normal lies along x (a side wall); w = +1 puts the bitangent, normal x tangent, along the image's up (+y, v
     * decreasing), the direction the normal map's green counts.
     */
    private static void tangent(float nx, float ny, float nz, ByteBuffer out) {
        double ax = 1, ay = 0, az = 0;
        if (Math.abs(nx) > 0.9) { ax = 0; ay = 1; }
        double d = ax * nx + ay * ny + az * nz;
        double tx = ax - d * nx, ty = ay - d * ny, tz = az - d * nz, len = Math.sqrt(tx * tx + ty * ty + tz * tz);
        tx /= len; ty /= len; tz /= len;
        double by = nz * tx - nx * tz;   // (n x t).y
        out.putFloat((float) tx).putFloat((float) ty).putFloat((float) tz).putFloat(by < 0 ? -1f : 1f);
    }

    private static ByteBuffer floats(int n) {
        return ByteBuffer.allocate(4 * n).order(ByteOrder.LITTLE_ENDIAN);
    }

    private static Map<String, Object> accessor(int view, int type, int count, String kind, float[] min, float[] max) {
        Map<String, Object> a = Json.object("bufferView", view, "componentType", type, "count", count, "type", kind);
        if (min != null) {
            a.put("min", min);
            a.put("max", max);
        }
        return a;
    }

    private static byte[] chunkHeader(int length, int type) {
        return ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN).putInt(length).putInt(type).array();
    }

    private static byte[] pad(byte[] b, byte with) {
        int n = (b.length + 3) & ~3;
        if (n == b.length) return b;
        byte[] out = java.util.Arrays.copyOf(b, n);
        java.util.Arrays.fill(out, b.length, n, with);
        return out;
    }

    /** The binary chunk: buffer views laid end to end, each starting on a 4-byte boundary. */
    private static final class Bin {
        private final ByteArrayOutputStream data = new ByteArrayOutputStream();
        private final List<Object> views = new ArrayList<>();

        int add(byte[] bytes, int target) {
            while (data.size() % 4 != 0) data.write(0);
            Map<String, Object> view = Json.object("buffer", 0, "byteOffset", data.size(), "byteLength", bytes.length);
            if (target != 0) view.put("target", target);
            views.add(view);
            data.writeBytes(bytes);
            return views.size() - 1;
        }

        int length() { return data.size(); }

        byte[] bytes() { return data.toByteArray(); }
    }
}
