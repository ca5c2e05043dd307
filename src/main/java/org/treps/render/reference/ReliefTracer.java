package org.treps.render.reference;

import org.treps.model.HeightMap;

/**
 * The relief by brute force, written independently of the shaders' horizon map and parallax march: rays are
 * marched in small steps through the bilinearly interpolated height field, in image pixels (x right, y down, z up,
 * a height of 1 standing {@code depth} pixels). Shadows sample the light as a disc, occlusion looks along
 * {@link #OCCLUSION_DIRECTIONS} azimuths (twice the bake's), parallax bisects the eye ray's first crossing.
 */
final class ReliefTracer {
    /** Azimuths the occlusion looks along. */
    static final int OCCLUSION_DIRECTIONS = 16;
    /** Points on the light's disc: one in the centre and rings around it (a Vogel spiral), for the penumbra. */
    static final int LIGHT_SAMPLES = 16;
    /** Occluders farther than this many depths subtend under 1 degree; occlusion stops looking there. */
    static final double OCCLUSION_REACH = 64;
    private static final double STEP = 0.5, BIAS = 0.02;

    private final float[] h;
    private final int w, ht;
    private final double depth, top;

    ReliefTracer(HeightMap heights, double depth) {
        this.h = heights.data();
        this.w = heights.width();
        this.ht = heights.height();
        this.depth = depth;
        double max = 0;
        for (float v : h) max = Math.max(max, v);
        this.top = max * depth;
    }

    /** The surface height in pixels at (x, y) in pixels, texel centres at +0.5, bilinear, edges clamped. */
    double height(double x, double y) {
        double fx = Math.max(0, Math.min(w - 1, x - 0.5)), fy = Math.max(0, Math.min(ht - 1, y - 0.5));
        int x0 = (int) fx, y0 = (int) fy, x1 = Math.min(w - 1, x0 + 1), y1 = Math.min(ht - 1, y0 + 1);
        double ax = fx - x0, ay = fy - y0;
        double a = h[y0 * w + x0] + (h[y0 * w + x1] - h[y0 * w + x0]) * ax;
        double b = h[y1 * w + x0] + (h[y1 * w + x1] - h[y1 * w + x0]) * ax;
        return (a + (b - a) * ay) * depth;
    }

    private boolean inside(double x, double y) { return x >= 0 && y >= 0 && x <= w && y <= ht; }

    /**
     * The fraction of a light of {@code radius} px centred at {@code (lx, ly, lz)} px that the surface point over
     * pixel centre {@code (x, y)} sees.
     */
    double visibility(double x, double y, double lx, double ly, double lz, double radius) {
        double z = height(x, y);
        // the disc faces the point: two axes perpendicular to the direction to the light's centre
        double dx = lx - x, dy = ly - y, dz = lz - z, len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double[] u = perpendicular(dx / len, dy / len, dz / len);
        double[] v = cross(dx / len, dy / len, dz / len, u);
        int seen = 0;
        for (int i = 0; i < LIGHT_SAMPLES; i++) {
            double r = radius * Math.sqrt((i + 0.5) / LIGHT_SAMPLES), a = i * 2.399963229728653;   // golden angle
            double px = lx + r * (Math.cos(a) * u[0] + Math.sin(a) * v[0]);
            double py = ly + r * (Math.cos(a) * u[1] + Math.sin(a) * v[1]);
            double pz = lz + r * (Math.cos(a) * u[2] + Math.sin(a) * v[2]);
            if (unblocked(x, y, z, px, py, pz)) seen++;
        }
        return (double) seen / LIGHT_SAMPLES;
    }

    /** Whether the segment from the surface point to the light point clears the height field. */
    private boolean unblocked(double x, double y, double z, double lx, double ly, double lz) {
        double dx = lx - x, dy = ly - y, run = Math.hypot(dx, dy);
        if (lz <= z) return false;
        if (run < 1e-9) return true;
        double slope = (lz - z) / run;
        for (double t = STEP; t < run; t += STEP) {
            double rayZ = z + slope * t;
            if (rayZ > top) return true;   // above the highest paint nothing can block it
            double qx = x + dx * t / run, qy = y + dy * t / run;
            if (!inside(qx, qy)) return true;
            if (height(qx, qy) > rayZ + BIAS) return false;
        }
        return true;
    }

    /** 1 − the mean over azimuths of the sine of the highest elevation seen from the surface point over (x, y). */
    double openness(double x, double y) {
        double z = height(x, y), sum = 0, reach = OCCLUSION_REACH * Math.max(depth, 1);
        for (int k = 0; k < OCCLUSION_DIRECTIONS; k++) {
            double a = 2 * Math.PI * k / OCCLUSION_DIRECTIONS, cx = Math.cos(a), cy = Math.sin(a);
            double best = 0;   // tangent of the highest elevation so far
            for (double t = 1; t <= reach; t += Math.max(STEP, t / 16)) {
                if ((top - z) / t <= best) break;   // nothing farther can rise higher
                double qx = x + cx * t, qy = y + cy * t;
                if (!inside(qx, qy)) break;
                best = Math.max(best, (height(qx, qy) - z) / t);
            }
            sum += best / Math.sqrt(1 + best * best);
        }
        return 1 - sum / OCCLUSION_DIRECTIONS;
    }

    /**
     * Where the ray from the eye {@code (ex, ey, ez)} px through the canvas-plane point {@code (sx, sy)} first meets
     * the relief, as {x, y} px: marched down from the top of the paint a tenth of a pixel at a time, then bisected.
     */
    double[] parallaxHit(double sx, double sy, double ex, double ey, double ez) {
        if (top <= 0) return new double[] {sx, sy};
        double travel = Math.hypot(ex - sx, ey - sy) / ez;   // horizontal pixels per pixel of height
        double dz = Math.min(top / 4, 0.1 / Math.max(travel, 1e-9));
        double above = top;
        for (double z = top; ; z -= dz) {
            double zc = Math.max(z, 0);
            if (height(sx + (ex - sx) * zc / ez, sy + (ey - sy) * zc / ez) >= zc) {
                double lo = zc, hi = above;   // lo is under the surface, hi above it
                for (int i = 0; i < 20; i++) {
                    double mid = (lo + hi) / 2;
                    if (height(sx + (ex - sx) * mid / ez, sy + (ey - sy) * mid / ez) >= mid) lo = mid; else hi = mid;
                }
                return new double[] {sx + (ex - sx) * lo / ez, sy + (ey - sy) * lo / ez};
            }
            above = zc;
            if (zc == 0) return new double[] {sx, sy};
        }
    }

    private static double[] perpendicular(double x, double y, double z) {
        double[] axis = Math.abs(z) < 0.9 ? new double[] {0, 0, 1} : new double[] {1, 0, 0};
        double[] p = cross(x, y, z, axis);
        double len = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        return new double[] {p[0] / len, p[1] / len, p[2] / len};
    }

    private static double[] cross(double x, double y, double z, double[] b) {
        return new double[] {y * b[2] - z * b[1], z * b[0] - x * b[2], x * b[1] - y * b[0]};
    }
}
