package org.treps.filters;

import java.util.List;

/**
 * Bump-shades the field as if lit from a direction: the normal of the surface z = depth * v dotted with
 * the light vector (azimuth counter-clockwise from +x, elevation above the canvas), clamped to 0..1.
 * A flat field gives sin(elevation). Makes faint ridges visible to a following edge detector.
 */
public record Emboss(double azimuth, double elevation, double depth) implements PlaneFilter {
    public static final FilterType<Emboss> TYPE = new FilterType<>("Emboss",
            "shade by a light from (azimuth, elevation): max(0, n . L)", Emboss.class,
            List.of(Param.ofDouble("azimuth", 0, 360, 135, "deg", "light direction in the canvas plane, counter-clockwise from +x"),
                    Param.ofDouble("elevation", 0, 90, 45, "deg", "light angle above the canvas"),
                    Param.ofDouble("depth", 0, 100, 4, "px", "how tall a value of 1 stands, in pixels")),
            true, true, v -> new Emboss((Double) v.get(0), (Double) v.get(1), (Double) v.get(2)),
            f -> List.of(f.azimuth, f.elevation, f.depth));

    public Emboss {
        if (!(azimuth >= 0 && azimuth <= 360)) throw new IllegalArgumentException("azimuth: " + azimuth + " lies outside 0..360");
        if (!(elevation >= 0 && elevation <= 90)) throw new IllegalArgumentException("elevation: " + elevation + " lies outside 0..90");
        if (!(depth >= 0 && depth <= 100)) throw new IllegalArgumentException("depth: " + depth + " lies outside 0..100");
    }

    public Emboss() {
        this(135, 45, 4);
    }

    @Override public FilterType<?> type() { return TYPE; }

    @Override public float[] applyToPlane(float[] src, int w, int h) {
        double az = Math.toRadians(azimuth), el = Math.toRadians(elevation);
        float lx = (float) (Math.cos(el) * Math.cos(az)), ly = (float) (Math.cos(el) * Math.sin(az)), lz = (float) Math.sin(el);
        float[] gx = new float[src.length], gy = new float[src.length];
        Planes.gradient3(src, w, h, 2, Edges.CLAMP, gx, gy);
        float k = (float) depth / 8f; // Sobel sums 8 times the slope
        float[] out = new float[src.length];
        for (int i = 0; i < src.length; i++) {
            float nx = -k * gx[i], ny = k * gy[i]; // gy runs down the rows; +y is up
            float dot = (nx * lx + ny * ly + lz) / (float) Math.sqrt(nx * nx + ny * ny + 1);
            out[i] = Planes.clamp01(dot);
        }
        return out;
    }
}
