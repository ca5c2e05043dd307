package org.treps.mesh;

import java.util.Arrays;

/**
 * A canvas as triangles in millimetres, X to the image's right, Y to its top, Z up, the origin at the
 * canvas's bottom-left corner on the print bed. Three parts, each with its own vertices (so each can carry
 * its own normals): the top surface, and when the size has a base, the side walls and the flat bottom,
 * which close it into a solid (every edge shared by exactly two triangles once vertices with equal
 * coordinates are merged; all triangles counter-clockwise seen from outside). Texture coordinates run
 * u = 0..1 left to right and v = 0..1 bottom to top (OBJ's convention; glTF's v is 1 - v).
 */
public final class CanvasMesh {
    /** One part: xyz and uv per vertex, a unit normal per vertex, three vertex indices per triangle. */
    public record Part(String name, float[] positions, float[] uvs, float[] normals, int[] triangles) {
        public int vertexCount() { return positions.length / 3; }
        public int triangleCount() { return triangles.length / 3; }
    }

    private final Part top;
    private final Part walls;
    private final Part bottom;
    private final double widthMm;
    private final double heightMm;
    private final double maxErrorMm;

    private CanvasMesh(Part top, Part walls, Part bottom, double widthMm, double heightMm, double maxErrorMm) {
        this.top = top;
        this.walls = walls;
        this.bottom = bottom;
        this.widthMm = widthMm;
        this.heightMm = heightMm;
        this.maxErrorMm = maxErrorMm;
    }

    /** The mesh of {@code surface} at {@code size}. */
    public static CanvasMesh of(TopSurface surface, MeshSize size) {
        int w = surface.width(), h = surface.height();
        double s = size.widthMm() / w;
        int n = surface.vertexCount();
        float[] pos = new float[3 * n], uv = new float[2 * n], nrm = new float[3 * n];
        // the accessors read once, not per vertex: this loop runs once a command, mostly in the interpreter, where each call costs
        double[] x = surface.x(), y = surface.y();
        float[] z = surface.z();
        double base = size.baseMm(), depth = size.depthMm();
        for (int i = 0; i < n; i++) {
            pos[3 * i] = (float) (x[i] * s);
            pos[3 * i + 1] = (float) (y[i] * s);
            pos[3 * i + 2] = (float) (base + z[i] * depth);
            uv[2 * i] = (float) (x[i] / w);
            uv[2 * i + 1] = (float) (y[i] / h);
            // the canvas's own normal: the normal map carries the relief's shading, as TRePS's renderers light it
            nrm[3 * i + 2] = 1;
        }
        Part top = new Part("top", pos, uv, nrm, surface.triangles().clone());
        Part walls = null, bottom = null;
        if (size.closed()) {
            int[] rim = rim(surface);
            walls = walls(pos, uv, rim);
            bottom = bottom(pos, uv, rim, size.widthMm(), h * s);
        }
        return new CanvasMesh(top, walls, bottom, size.widthMm(), h * s, surface.maxError() * size.depthMm());
    }

    public Part top() { return top; }
    /** The side walls, or null without a base. */
    public Part walls() { return walls; }
    /** The flat bottom at z = 0, or null without a base. */
    public Part bottom() { return bottom; }

    /** The parts there are: the top, then walls and bottom when closed. */
    public java.util.List<Part> parts() {
        return walls == null ? java.util.List.of(top) : java.util.List.of(top, walls, bottom);
    }

    public double widthMm() { return widthMm; }
    public double heightMm() { return heightMm; }
    /** The largest distance (mm, along z) between the top surface and the relief at any pixel centre. */
    public double maxErrorMm() { return maxErrorMm; }
    public int triangleCount() { return parts().stream().mapToInt(Part::triangleCount).sum(); }

    /**
     * The top surface's edges along the canvas border, as pairs (from, to) of vertex indices in the
     * counter-clockwise order of the triangles that own them: an edge lies on the border exactly when both
     * its ends lie on the same side of the canvas.
     */
    private static int[] rim(TopSurface s) {
        int[] t = s.triangles();
        double w = s.width(), h = s.height();
        double[] x = s.x(), y = s.y();
        // the canvas sides each vertex lies on, one bit a side: an edge lies on a side when both its ends share that bit
        byte[] sides = new byte[x.length];
        for (int v = 0; v < sides.length; v++)
            sides[v] = (byte) ((x[v] == 0 ? 1 : 0) | (x[v] == w ? 2 : 0) | (y[v] == 0 ? 4 : 0) | (y[v] == h ? 8 : 0));
        int[] out = new int[64];
        int k = 0;
        for (int e = 0; e < t.length; e += 3) {
            int a = t[e], b = t[e + 1], c = t[e + 2];
            int sa = sides[a], sb = sides[b], sc = sides[c];
            if ((sa | sb | sc) == 0) continue;
            if (k + 6 > out.length) out = Arrays.copyOf(out, out.length * 2);
            if ((sa & sb) != 0) { out[k++] = a; out[k++] = b; }
            if ((sb & sc) != 0) { out[k++] = b; out[k++] = c; }
            if ((sc & sa) != 0) { out[k++] = c; out[k++] = a; }
        }
        return Arrays.copyOf(out, k);
    }

    /** A quad under every rim edge a to b, down to z = 0: (a0, b0, b) and (a0, b, a) face outward. */
    private static Part walls(float[] top, float[] topUv, int[] rim) {
        int edges = rim.length / 2;
        float[] pos = new float[edges * 4 * 3], uv = new float[edges * 4 * 2], nrm = new float[edges * 4 * 3];
        int[] tri = new int[edges * 6];
        for (int e = 0; e < edges; e++) {
            int a = rim[2 * e], b = rim[2 * e + 1], v = 4 * e;
            put(pos, v, top, a, false);
            put(pos, v + 1, top, b, false);
            put(pos, v + 2, top, b, true);
            put(pos, v + 3, top, a, true);
            for (int k = 0; k < 4; k++) System.arraycopy(topUv, 2 * (k == 0 || k == 3 ? a : b), uv, 2 * (v + k), 2);
            // outward: the edge runs counter-clockwise round the canvas, so outward is its direction turned clockwise
            float dx = top[3 * b] - top[3 * a], dy = top[3 * b + 1] - top[3 * a + 1];
            float len = (float) Math.hypot(dx, dy);
            for (int k = 0; k < 4; k++) {
                nrm[3 * (v + k)] = dy / len;
                nrm[3 * (v + k) + 1] = -dx / len;
            }
            int a0 = v + 3, b0 = v + 2, bt = v + 1, at = v;
            tri[6 * e] = a0;
            tri[6 * e + 1] = b0;
            tri[6 * e + 2] = bt;
            tri[6 * e + 3] = a0;
            tri[6 * e + 4] = bt;
            tri[6 * e + 5] = at;
        }
        return new Part("walls", pos, uv, nrm, tri);
    }

    /** A fan from the canvas's centre to every rim edge, at z = 0, facing down. */
    private static Part bottom(float[] top, float[] topUv, int[] rim, double widthMm, double heightMm) {
        int edges = rim.length / 2;
        float[] pos = new float[(2 * edges + 1) * 3], uv = new float[(2 * edges + 1) * 2], nrm = new float[(2 * edges + 1) * 3];
        int[] tri = new int[edges * 3];
        pos[0] = (float) (widthMm / 2);
        pos[1] = (float) (heightMm / 2);
        uv[0] = 0.5f;
        uv[1] = 0.5f;
        for (int e = 0; e < edges; e++) {
            int a = rim[2 * e], b = rim[2 * e + 1], v = 1 + 2 * e;
            put(pos, v, top, a, true);
            put(pos, v + 1, top, b, true);
            System.arraycopy(topUv, 2 * a, uv, 2 * v, 2);
            System.arraycopy(topUv, 2 * b, uv, 2 * (v + 1), 2);
            tri[3 * e] = 0;
            tri[3 * e + 1] = v + 1;
            tri[3 * e + 2] = v;
        }
        for (int i = 0; i < 2 * edges + 1; i++) nrm[3 * i + 2] = -1;
        return new Part("bottom", pos, uv, nrm, tri);
    }

    private static void put(float[] pos, int v, float[] top, int from, boolean onBed) {
        pos[3 * v] = top[3 * from];
        pos[3 * v + 1] = top[3 * from + 1];
        pos[3 * v + 2] = onBed ? 0 : top[3 * from + 2];
    }
}
