package org.treps.painterly;

import java.util.List;
import java.util.SplittableRandom;
import org.treps.model.ControlPoint;

/**
 * Renders a {@link BrushStroke} into its own RGBA image: a soft-edged disc swept along a Catmull-Rom
 * spline through the control points, its radius following the pressure, with alpha = coverage and a
 * bristle texture of luminance ridges running along the stroke (so edge filters later find them).
 * The result depends on nothing but the stroke and the canvas size, so rendering twice gives equal pixels.
 */
final class StrokeRasterizer {
    private static final int LUT_SIZE = 1024;
    private static final int SHADE_STEP = 3;
    /** cos(2 pi i / LUT_SIZE) from StrictMath, so the texture is the same on every JVM. */
    private static final float[] COS = new float[LUT_SIZE];

    static {
        for (int i = 0; i < LUT_SIZE; i++) COS[i] = (float) StrictMath.cos(2 * StrictMath.PI * i / LUT_SIZE);
    }

    private StrokeRasterizer() {}

    /** The sampled centre line of a stroke with the local radius and arc length at each sample. */
    record Path(float[] x, float[] y, float[] radius, float[] along, int count) {}

    /** Width of the soft edge in pixels: about a quarter radius, at least one pixel for anti-aliasing. */
    static float softEdge(double radius) {
        return (float) Math.max(1.0, Math.min(3.0, 0.25 * radius));
    }

    /** Radius at a control point: pressure 1 gives the full brush, pressure 0 half of it. */
    static float localRadius(double radius, double pressure) {
        return (float) (radius * (0.5 + 0.5 * pressure));
    }

    static Path path(BrushStroke s) {
        List<ControlPoint> pts = s.points();
        int n = pts.size();
        if (n == 1) {
            ControlPoint p = pts.get(0);
            float r = localRadius(s.radius(), p.pressure());
            return new Path(new float[] {(float) p.x()}, new float[] {(float) p.y()}, new float[] {r}, new float[] {0}, 1);
        }
        // a span of length L gets about L / (R/4) segments: smooth edges without paying for many tiny ones
        float step = (float) Math.max(1.0, s.radius() / 4);
        int total = 1;
        int[] pieces = new int[n - 1];
        for (int i = 0; i + 1 < n; i++) {
            double len = StrictMath.hypot(pts.get(i + 1).x() - pts.get(i).x(), pts.get(i + 1).y() - pts.get(i).y());
            pieces[i] = Math.max(1, Math.min(64, (int) Math.ceil(len / step)));
            total += pieces[i];
        }
        float[] xs = new float[total], ys = new float[total], rs = new float[total], as = new float[total];
        int k = 0;
        for (int i = 0; i + 1 < n; i++) {
            ControlPoint p0 = pts.get(Math.max(0, i - 1)), p1 = pts.get(i), p2 = pts.get(i + 1), p3 = pts.get(Math.min(n - 1, i + 2));
            for (int j = 0; j < pieces[i]; j++) {
                double t = (double) j / pieces[i];
                xs[k] = (float) catmullRom(p0.x(), p1.x(), p2.x(), p3.x(), t);
                ys[k] = (float) catmullRom(p0.y(), p1.y(), p2.y(), p3.y(), t);
                rs[k] = localRadius(s.radius(), p1.pressure() + (p2.pressure() - p1.pressure()) * t);
                k++;
            }
        }
        ControlPoint last = pts.get(n - 1);
        xs[k] = (float) last.x();
        ys[k] = (float) last.y();
        rs[k] = localRadius(s.radius(), last.pressure());
        for (int i = 1; i < total; i++) {
            float dx = xs[i] - xs[i - 1], dy = ys[i] - ys[i - 1];
            as[i] = as[i - 1] + (float) Math.sqrt(dx * dx + dy * dy);
        }
        return new Path(xs, ys, rs, as, total);
    }

    private static double catmullRom(double p0, double p1, double p2, double p3, double t) {
        double t2 = t * t, t3 = t2 * t;
        return 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (3 * p1 - p0 - 3 * p2 + p3) * t3);
    }

    /** The canvas rectangle {x, y, w, h} the stroke image covers, clipped to the canvas. */
    static int[] bounds(BrushStroke s, Path p, int canvasWidth, int canvasHeight) {
        float minX = Float.MAX_VALUE, minY = Float.MAX_VALUE, maxX = -Float.MAX_VALUE, maxY = -Float.MAX_VALUE;
        float pad = softEdge(s.radius()) + 1;
        for (int i = 0; i < p.count(); i++) {
            float r = p.radius()[i] + pad;
            minX = Math.min(minX, p.x()[i] - r);
            minY = Math.min(minY, p.y()[i] - r);
            maxX = Math.max(maxX, p.x()[i] + r);
            maxY = Math.max(maxY, p.y()[i] + r);
        }
        int x0 = Math.max(0, (int) Math.floor(minX)), y0 = Math.max(0, (int) Math.floor(minY));
        int x1 = Math.min(canvasWidth, (int) Math.ceil(maxX)), y1 = Math.min(canvasHeight, (int) Math.ceil(maxY));
        if (x1 <= x0 || y1 <= y0) throw new IllegalArgumentException("stroke lies outside the canvas: " + s.points());
        return new int[] {x0, y0, x1 - x0, y1 - y0};
    }

    static int[] bounds(BrushStroke s, int canvasWidth, int canvasHeight) {
        return bounds(s, path(s), canvasWidth, canvasHeight);
    }

    static StrokeImage render(BrushStroke s, int canvasWidth, int canvasHeight) {
        Path p = path(s);
        int[] box = bounds(s, p, canvasWidth, canvasHeight);
        int bx = box[0], by = box[1], w = box[2], h = box[3];
        float[] inside = new float[w * h];
        float[] across = new float[w * h];
        float[] along = new float[w * h];
        java.util.Arrays.fill(inside, Float.MAX_VALUE);
        float soft = softEdge(s.radius());
        int segments = Math.max(1, p.count() - 1);
        for (int i = 0; i < segments; i++) {
            int j = Math.min(i + 1, p.count() - 1);
            sweepSegment(p, i, j, soft, bx, by, w, h, inside, across, along);
        }
        return shade(s, bx, by, w, h, soft, inside, across, along);
    }

    /**
     * Records, for every pixel near segment i..j, its signed distance to the brush edge when that is the
     * nearest so far, with the across/along stroke coordinates of the nearest point for the texture.
     */
    private static void sweepSegment(Path p, int i, int j, float soft, int bx, int by, int w, int h,
                                     float[] inside, float[] across, float[] along) {
        float ax = p.x()[i], ay = p.y()[i], dx = p.x()[j] - ax, dy = p.y()[j] - ay;
        float ra = p.radius()[i], rb = p.radius()[j], sa = p.along()[i];
        float len2 = dx * dx + dy * dy;
        float len = (float) Math.sqrt(len2);
        float ux = len > 0 ? dx / len : 1, uy = len > 0 ? dy / len : 0;
        float reach = Math.max(ra, rb) + soft + 1;
        int x0 = Math.max(bx, (int) Math.floor(Math.min(ax, ax + dx) - reach));
        int x1 = Math.min(bx + w, (int) Math.ceil(Math.max(ax, ax + dx) + reach));
        int y0 = Math.max(by, (int) Math.floor(Math.min(ay, ay + dy) - reach));
        int y1 = Math.min(by + h, (int) Math.ceil(Math.max(ay, ay + dy) + reach));
        for (int y = y0; y < y1; y++) {
            float py = y + 0.5f - ay;
            int row = (y - by) * w - bx;
            for (int x = x0; x < x1; x++) {
                float px = x + 0.5f - ax;
                float t = len2 > 0 ? (px * dx + py * dy) / len2 : 0;
                t = t < 0 ? 0 : Math.min(t, 1);
                float ex = px - t * dx, ey = py - t * dy;
                float v = (float) Math.sqrt(ex * ex + ey * ey) - (ra + (rb - ra) * t);
                int k = row + x;
                if (v < inside[k]) {
                    inside[k] = v;
                    across[k] = ux * py - uy * px;
                    along[k] = sa + t * len;
                }
            }
        }
    }

    /** Turns distances into coverage and paints the bristle ridges. */
    private static StrokeImage shade(BrushStroke s, int bx, int by, int w, int h, float soft,
                                     float[] inside, float[] across, float[] along) {
        float radius = (float) s.radius();
        // ridges every 2.5..6 px: wide enough to survive a 3x3 edge filter, narrow enough to read as bristles
        float period = Math.max(2.5f, Math.min(6f, 0.3f * radius));
        int bristles = (int) Math.ceil(2 * (radius + soft + 1) / period) + 2;
        float[] strength = new float[bristles], offset = new float[bristles], phase = new float[bristles];
        SplittableRandom random = new SplittableRandom(s.textureSeed());
        for (int k = 0; k < bristles; k++) {
            strength[k] = 0.4f + 0.6f * (float) random.nextDouble();
            offset[k] = (float) random.nextDouble() - 0.5f;
            phase[k] = (float) random.nextDouble();
        }
        int cr = (s.colourRgb() >>> 16) & 0xFF, cg = (s.colourRgb() >>> 8) & 0xFF, cb = s.colourRgb() & 0xFF;
        float luma = 0.299f * cr + 0.587f * cg + 0.114f * cb;
        float amplitude = 10 + 0.08f * luma;
        float alongScale = LUT_SIZE / (2.5f * radius);
        float opacity = (float) s.opacity();
        int[] argb = new int[w * h];
        for (int k = 0; k < argb.length; k++) {
            float v = inside[k];
            if (v >= 0.5f * soft) continue;
            float c = v <= -0.5f * soft ? 1 : 0.5f - v / soft;
            c = c * c * (3 - 2 * c);
            int alpha = Math.round(c * opacity * 255);
            if (alpha == 0) continue;
            float q = (across[k] + radius + soft + 1) / period;
            int b = Math.max(0, Math.min(bristles - 1, (int) Math.floor(q)));
            float ridge = 0.5f - 0.5f * COS[(int) ((q - (float) Math.floor(q)) * LUT_SIZE) & (LUT_SIZE - 1)];
            float sway = 0.75f + 0.25f * COS[((int) (along[k] * alongScale + phase[b] * LUT_SIZE)) & (LUT_SIZE - 1)];
            // shades in steps of 3 levels: invisible in the paint, yet the atlas PNGs come out a quarter smaller
            int delta = SHADE_STEP * Math.round(amplitude * (strength[b] * sway * (2 * ridge - 1) + 0.4f * offset[b]) / SHADE_STEP);
            argb[k] = alpha << 24 | clamp(cr + delta) << 16 | clamp(cg + delta) << 8 | clamp(cb + delta);
        }
        return new StrokeImage(bx, by, w, h, argb);
    }

    private static int clamp(int level) {
        return level < 0 ? 0 : Math.min(level, 255);
    }
}
