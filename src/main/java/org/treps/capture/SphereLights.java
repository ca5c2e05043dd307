package org.treps.capture;

import java.util.Locale;
import java.util.Optional;

/**
 * Light directions from the highlight on a glossy sphere in the frame (RTIBuilder's highlight method): under an
 * orthographic view the highlight sits where the sphere's normal halves the angle between the camera and the
 * light, so the light is the camera direction mirrored about that normal. Positions are in pixels from the image's
 * top-left corner (a pixel's centre is at +0.5).
 */
public final class SphereLights {
    /** Pixels within this share of the radius count as the sphere; its rim mirrors the room at grazing angles. */
    static final double INNER = 0.95;

    private SphereLights() {}

    /** The sphere's outline in the image. */
    public record Circle(double cx, double cy, double radius) {
        /** Pixels within {@code scale} radii of the centre: what the fit leaves out. */
        public boolean[] mask(int w, int h, double scale) {
            boolean[] m = new boolean[w * h];
            double r = radius * scale;
            for (int y = Math.max(0, (int) (cy - r - 1)); y < Math.min(h, (int) (cy + r + 2)); y++)
                for (int x = Math.max(0, (int) (cx - r - 1)); x < Math.min(w, (int) (cx + r + 2)); x++) {
                    double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
                    if (dx * dx + dy * dy <= r * r) m[y * w + x] = true;
                }
            return m;
        }

        @Override public String toString() { return String.format(Locale.ROOT, "%.1f,%.1f radius %.1f", cx, cy, radius); }
    }

    /** The direction towards the light whose mirror highlight sits at {@code (hx, hy)} on {@code sphere}. */
    public static double[] fromHighlight(double hx, double hy, Circle sphere) {
        double nx = (hx - sphere.cx()) / sphere.radius(), ny = -(hy - sphere.cy()) / sphere.radius();
        double r2 = nx * nx + ny * ny;
        if (r2 > 1) { double s = 1 / Math.sqrt(r2); nx *= s; ny *= s; r2 = 1; }
        double nz = Math.sqrt(1 - r2);
        // l = 2 (n·v) n - v with v = (0, 0, 1), the orthographic camera's direction
        return new double[] {2 * nz * nx, 2 * nz * ny, 2 * nz * nz - 1};
    }

    /**
     * The light of one photo: the intensity-weighted centre of the brightest blob inside the sphere, or null when
     * the sphere shows no highlight clearly brighter than itself.
     */
    public static double[] direction(PhotoSet.Photo photo, int w, int h, Circle s) {
        double r = s.radius() * INNER;
        int y0 = Math.max(0, (int) Math.floor(s.cy() - r)), y1 = Math.min(h - 1, (int) Math.ceil(s.cy() + r));
        int x0 = Math.max(0, (int) Math.floor(s.cx() - r)), x1 = Math.min(w - 1, (int) Math.ceil(s.cx() + r));
        if (y0 > y1 || x0 > x1) return null;
        int bw = x1 - x0 + 1;
        float[] lum = new float[bw * (y1 - y0 + 1)];
        float[] rgb = new float[3 * w];
        float max = 0;
        double sum = 0;
        int count = 0;
        for (int y = y0; y <= y1; y++) {
            photo.row(y, rgb);
            for (int x = x0; x <= x1; x++) {
                double dx = x + 0.5 - s.cx(), dy = y + 0.5 - s.cy();
                float v = -1;
                if (dx * dx + dy * dy <= r * r) {
                    v = PhotometricFit.luminance(rgb[3 * x], rgb[3 * x + 1], rgb[3 * x + 2]);
                    max = Math.max(max, v);
                    sum += v;
                    count++;
                }
                lum[(y - y0) * bw + x - x0] = v;
            }
        }
        if (count == 0 || max < 4 * (sum / count) + 0.02) return null;
        float cut = 0.5f * max;
        double sw = 0, sx = 0, sy = 0;
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                float v = lum[(y - y0) * bw + x - x0];
                if (v < cut) continue;
                double wt = v - cut;
                sw += wt;
                sx += wt * (x + 0.5);
                sy += wt * (y + 0.5);
            }
        return sw > 0 ? fromHighlight(sx / sw, sy / sw, s) : null;
    }

    /**
     * Finds a dark round object in every photo: the pixels whose mean over the set is under a fifth of the image's
     * median mean, the largest connected patch of them, its bounding box's centre and half-size. Empty when that patch
     * is not round (its box's sides differ by over 15%, or it fills under 60% of the box) or smaller than 6 pixels across.
     */
    public static Optional<Circle> find(PhotoSet photos) {
        int w = photos.width(), h = photos.height(), n = w * h;
        float[] mean = new float[n];
        float[] rgb = new float[3 * w];
        for (int k = 0; k < photos.count(); k++) {
            PhotoSet.Photo p = photos.photo(k);
            for (int y = 0; y < h; y++) {
                p.row(y, rgb);
                for (int x = 0; x < w; x++) mean[y * w + x] += PhotometricFit.luminance(rgb[3 * x], rgb[3 * x + 1], rgb[3 * x + 2]);
            }
        }
        float[] sorted = mean.clone();
        java.util.Arrays.sort(sorted);
        float cut = 0.2f * sorted[n / 2];
        boolean[] dark = new boolean[n];
        for (int i = 0; i < n; i++) dark[i] = mean[i] < cut;
        int[] label = new int[n];
        int[] stack = new int[n];
        int best = 0, bestArea = 0, bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
        int next = 0;
        for (int start = 0; start < n; start++) {
            if (!dark[start] || label[start] != 0) continue;
            int id = ++next, top = 0, area = 0;
            int minX = w, maxX = -1, minY = h, maxY = -1;
            stack[top++] = start;
            label[start] = id;
            while (top > 0) {
                int i = stack[--top];
                int x = i % w, y = i / w;
                area++;
                minX = Math.min(minX, x); maxX = Math.max(maxX, x); minY = Math.min(minY, y); maxY = Math.max(maxY, y);
                int[] nb = {x > 0 ? i - 1 : -1, x + 1 < w ? i + 1 : -1, y > 0 ? i - w : -1, y + 1 < h ? i + w : -1};
                for (int j : nb) if (j >= 0 && dark[j] && label[j] == 0) { label[j] = id; stack[top++] = j; }
            }
            if (area > bestArea) { bestArea = area; best = id; bx0 = minX; bx1 = maxX; by0 = minY; by1 = maxY; }
        }
        if (best == 0) return Optional.empty();
        double bw = bx1 - bx0 + 1, bh = by1 - by0 + 1;
        if (Math.min(bw, bh) < 6 || Math.abs(bw - bh) > 0.15 * Math.max(bw, bh) || bestArea < 0.6 * bw * bh) return Optional.empty();
        // the rim mirrors the room and may read brighter than the cut, so the box is the sphere less a thin ring:
        // the outline itself is where the mean crosses half the canvas's level just outside, on rays from the centre
        Circle coarse = new Circle(bx0 + bw / 2, by0 + bh / 2, (bw + bh) / 4);
        Circle fine = refine(mean, w, h, coarse);
        return Optional.of(fine != null ? fine : coarse);
    }

    /** The outline's crossing (halfway between the rim's level and the canvas's) on 360 rays, then the least-squares circle through them (Kasa's fit), null when too few rays cross. */
    static Circle refine(float[] mean, int w, int h, Circle c) {
        int rays = 360;
        double[] px = new double[rays], py = new double[rays];
        int n = 0;
        for (int k = 0; k < rays; k++) {
            double a = 2 * Math.PI * k / rays, dx = Math.cos(a), dy = Math.sin(a);
            double outside = 0;
            int m = 0;
            for (double t = 1.25; t <= 1.45; t += 0.05) {
                double v = sample(mean, w, h, c.cx() + dx * c.radius() * t, c.cy() + dy * c.radius() * t);
                if (!Double.isNaN(v)) { outside += v; m++; }
            }
            double inside = 0;
            int mi = 0;
            for (double t = 0.90; t <= 0.951; t += 0.025) {
                double v = sample(mean, w, h, c.cx() + dx * c.radius() * t, c.cy() + dy * c.radius() * t);
                if (!Double.isNaN(v)) { inside += v; mi++; }
            }
            if (m == 0 || mi == 0) continue;
            // a blurred step crosses the mean of its two levels at the step itself
            double half = 0.5 * (outside / m + inside / mi), prev = Double.NaN, step = 0.05;
            // inwards from just outside: the first fall below that level is the outline
            for (double t = c.radius() * 1.2; t > c.radius() * 0.8; t -= step) {
                double v = sample(mean, w, h, c.cx() + dx * t, c.cy() + dy * t);
                if (Double.isNaN(v)) break;
                if (v < half && !Double.isNaN(prev)) {
                    double at = t + step * (half - v) / (prev - v);
                    px[n] = c.cx() + dx * at;
                    py[n] = c.cy() + dy * at;
                    n++;
                    break;
                }
                prev = v;
            }
        }
        if (n < rays / 4) return null;
        // Kasa: x² + y² + D x + E y + F = 0 by least squares
        double[][] a = new double[3][3];
        double[] b = new double[3];
        for (int i = 0; i < n; i++) {
            double[] f = {px[i], py[i], 1};
            double r = -(px[i] * px[i] + py[i] * py[i]);
            for (int u = 0; u < 3; u++) {
                b[u] += f[u] * r;
                for (int v = 0; v < 3; v++) a[u][v] += f[u] * f[v];
            }
        }
        double[] s = Flatten.solve(a, b);
        if (s == null) return null;
        double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
        if (!(r2 > 0)) return null;
        Circle fine = new Circle(cx, cy, Math.sqrt(r2));
        return Math.hypot(cx - c.cx(), cy - c.cy()) < 0.2 * c.radius() && Math.abs(fine.radius() - c.radius()) < 0.2 * c.radius() ? fine : null;
    }

    /** Bilinear, with pixel centres at +0.5; NaN outside the image. */
    private static double sample(float[] img, int w, int h, double x, double y) {
        double fx = x - 0.5, fy = y - 0.5;
        int x0 = (int) Math.floor(fx), y0 = (int) Math.floor(fy);
        if (x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) return Double.NaN;
        double tx = fx - x0, ty = fy - y0;
        int i = y0 * w + x0;
        return (img[i] * (1 - tx) + img[i + 1] * tx) * (1 - ty) + (img[i + w] * (1 - tx) + img[i + w + 1] * tx) * ty;
    }
}
