package org.treps.filters;

import java.util.List;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/**
 * Surface normals of z = strength * h (strength: how many pixels a height of 1 stands). FOUR_CROSS is
 * the seed's Algorithm 4.1: the four cross products of the vectors to the neighbours above, right,
 * below and left, averaged and normalised; summed, they reduce exactly to ((zL - zR)/2, (zB - zT)/2, 1),
 * which is what runs. SOBEL uses the Sobel derivatives (smoother). Edges clamp or wrap (tileable).
 * The normal map always has +y up; {@code yAxis} is the convention exports default to (OpenGL up,
 * DirectX down). The height passes through unchanged.
 */
public record NormalMapFilter(Method method, double strength, Edges edges, YAxis yAxis) implements TextureFilter {
    public enum Method { FOUR_CROSS, SOBEL }

    public static final double MAX_STRENGTH = 1000;

    public static final FilterType<NormalMapFilter> TYPE = new FilterType<>("NormalMap",
            "surface normals of the height field (Algorithm 4.1 or Sobel)", NormalMapFilter.class,
            List.of(Param.ofEnum("method", Method.class, Method.FOUR_CROSS, "four cross products (Algorithm 4.1) or Sobel"),
                    Param.ofDouble("strength", 0, MAX_STRENGTH, 8, "px", "bumpiness: how many pixels a height of 1 stands"),
                    Param.ofEnum("edges", Edges.class, Edges.CLAMP, "border pixels repeat (clamp) or tile (wrap)"),
                    Param.ofEnum("yAxis", YAxis.class, YAxis.UP, "export convention: up (OpenGL) or down (DirectX)")),
            false, true, v -> new NormalMapFilter((Method) v.get(0), (Double) v.get(1), (Edges) v.get(2), (YAxis) v.get(3)),
            f -> List.of(f.method, f.strength, f.edges, f.yAxis));

    public NormalMapFilter {
        java.util.Objects.requireNonNull(method, "method");
        java.util.Objects.requireNonNull(edges, "edges");
        java.util.Objects.requireNonNull(yAxis, "yAxis");
        if (!(strength >= 0 && strength <= MAX_STRENGTH))
            throw new IllegalArgumentException("strength: " + strength + " lies outside 0.." + (int) MAX_STRENGTH);
    }

    public NormalMapFilter() {
        this(Method.FOUR_CROSS, 8, Edges.CLAMP, YAxis.UP);
    }

    @Override public FilterType<?> type() { return TYPE; }

    /** The height passes through; the normals come from {@link #normals}. */
    @Override public HeightMap apply(HeightMap src) {
        return src.copy();
    }

    /** @param src not modified. @return unit normals, +x right, +y up, +z out of the canvas */
    public NormalMap normals(HeightMap src) {
        int w = src.width(), h = src.height();
        float[] z = src.data();
        float[] out = new float[3 * w * h];
        float s = (float) strength;
        for (int y = 0; y < h; y++) {
            int above = edges.index(y - 1, h) * w, row = y * w, below = edges.index(y + 1, h) * w;
            pixel(z, out, s, above, row, below, 0, edges.index(-1, w), edges.index(1, w));
            // interior: plain offsets, no border lookups (this loop is most of the work on big canvases)
            for (int x = 1; x < w - 1; x++) pixel(z, out, s, above, row, below, x, x - 1, x + 1);
            if (w > 1) pixel(z, out, s, above, row, below, w - 1, w - 2, edges.index(w, w));
        }
        return new NormalMap(w, h, out);
    }

    private void pixel(float[] z, float[] out, float s, int above, int row, int below, int x, int l, int r) {
        if (method == Method.FOUR_CROSS) {
            float half = s * 0.5f;
            put(out, row + x, half * (z[row + l] - z[row + r]) + 0f, half * (z[below + x] - z[above + x]) + 0f);
            return;
        }
        // Sobel: Gx = [1 2 1]^T (x) [-1 0 1], Gy its transpose down the rows; both sum 8 times the slope
        float tl = z[above + l], t = z[above + x], tr = z[above + r];
        float ml = z[row + l], mr = z[row + r];
        float bl = z[below + l], b = z[below + x], br = z[below + r];
        float gx = (tr + 2 * mr + br) - (tl + 2 * ml + bl);
        float gy = (bl + 2 * b + br) - (tl + 2 * t + tr);
        float k = s / 8f;
        put(out, row + x, -k * gx + 0f, k * gy + 0f);
    }

    private static void put(float[] out, int i, float nx, float ny) {
        float inv = (float) (1 / Math.sqrt(nx * nx + ny * ny + 1f));
        out[3 * i] = nx * inv;
        out[3 * i + 1] = ny * inv;
        out[3 * i + 2] = inv;
    }
}
