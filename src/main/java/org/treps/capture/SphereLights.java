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

    /** Half the side of the window round the brightest pixel that the highlight is measured in, pixels. */
    static final int WINDOW = 5;

    /**
     * The light of one photo, or null when the sphere shows no highlight clearly brighter than itself. Round the
     * brightest pixel, each pixel of an 11x11 window brighter than the window's surround (the median of a 2-pixel ring
     * round it: the sphere's own reflection of the room) votes for its own mirror direction with its excess
     * brightness, and the light is the normalised sum. Not the centroid of the pixels above half the peak: in an
     * 8-bit photo the highlight's core is a clipped plateau of 2-5 pixels whose centroid is only good to a third
     * of a pixel (1.9° worst on the Cycles sphere, 38 pixels across); the unclipped halo round it carries where
     * the plateau's centre is (1.3°). Voting in light space rather than averaging positions keeps the
     * foreshortening of a highlight away from the sphere's centre out of the estimate.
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
        int peak = -1;
        double sum = 0;
        int count = 0;
        for (int y = y0; y <= y1; y++) {
            photo.row(y, rgb);
            for (int x = x0; x <= x1; x++) {
                double dx = x + 0.5 - s.cx(), dy = y + 0.5 - s.cy();
                float v = -1;
                if (dx * dx + dy * dy <= r * r) {
                    v = PhotometricFit.luminance(rgb[3 * x], rgb[3 * x + 1], rgb[3 * x + 2]);
                    if (v > max) { max = v; peak = (y - y0) * bw + x - x0; }
                    sum += v;
                    count++;
                }
                lum[(y - y0) * bw + x - x0] = v;
            }
        }
        if (count == 0 || max < 4 * (sum / count) + 0.02) return null;
        int px = x0 + peak % bw, py = y0 + peak / bw;
        // the surround: the ring of pixels 1-2 outside the window, inside the sphere
        java.util.List<Float> ring = new java.util.ArrayList<>();
        for (int y = py - WINDOW - 2; y <= py + WINDOW + 2; y++)
            for (int x = px - WINDOW - 2; x <= px + WINDOW + 2; x++) {
                if (Math.abs(x - px) <= WINDOW && Math.abs(y - py) <= WINDOW) continue;
                float v = at(lum, bw, x0, y0, x1, y1, x, y);
                if (v >= 0) ring.add(v);
            }
        java.util.Collections.sort(ring);
        double cut = ring.isEmpty() ? 0 : ring.get(ring.size() / 2);
        double lx = 0, ly = 0, lz = 0;
        for (int y = py - WINDOW; y <= py + WINDOW; y++)
            for (int x = px - WINDOW; x <= px + WINDOW; x++) {
                float v = at(lum, bw, x0, y0, x1, y1, x, y);
                if (!(v > cut)) continue;
                double[] l = fromHighlight(x + 0.5, y + 0.5, s);
                double wt = v - cut;
                lx += wt * l[0]; ly += wt * l[1]; lz += wt * l[2];
            }
        double len = Math.sqrt(lx * lx + ly * ly + lz * lz);
        return len > 0 ? new double[] {lx / len, ly / len, lz / len} : null;
    }

    /** The window's luminance at image pixel (x, y), negative outside the sphere or the window. */
    private static float at(float[] lum, int bw, int x0, int y0, int x1, int y1, int x, int y) {
        return x < x0 || x > x1 || y < y0 || y > y1 ? -1 : lum[(y - y0) * bw + x - x0];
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
        // the outline itself is where the mean rises steepest, on rays from the centre
        Circle coarse = new Circle(bx0 + bw / 2, by0 + bh / 2, (bw + bh) / 4);
        Circle fine = refine(mean, w, h, coarse);
        // once more from the refined outline: the rays then cross the edge square on, wherever the box put the centre
        Circle finer = fine != null ? refine(mean, w, h, fine) : null;
        return Optional.of(finer != null ? finer : fine != null ? fine : coarse);
    }

    /**
     * The outline on 360 rays from the centre: where the mean rises steepest from the sphere to the canvas, to a
     * twentieth of a pixel by a parabola through the gradient's peak; then the least-squares circle through those
     * points (Kasa's fit), null when too few rays find one. Not the halfway level between the sphere's inside and
     * the canvas: a glossy sphere's rim mirrors the lit canvas at grazing angles (Fresnel), so its level climbs
     * towards the edge and the halfway level is crossed inside the true outline (a 1.5% small radius, a degree
     * at the highlights near the rim). The step itself stays the steepest point whatever the rim does.
     */
    static Circle refine(float[] mean, int w, int h, Circle c) {
        int rays = 360;
        double[] px = new double[rays], py = new double[rays];
        int n = 0;
        double step = 0.05;
        int steps = (int) Math.round(0.4 * c.radius() / step);
        double[] profile = new double[steps + 1];
        for (int k = 0; k < rays; k++) {
            double a = 2 * Math.PI * k / rays, dx = Math.cos(a), dy = Math.sin(a);
            double t0 = 0.8 * c.radius();
            boolean inside = true;
            for (int j = 0; j <= steps && inside; j++) {
                profile[j] = sample(mean, w, h, c.cx() + dx * (t0 + j * step), c.cy() + dy * (t0 + j * step));
                inside = !Double.isNaN(profile[j]);
            }
            if (!inside) continue;
            // the central difference's peak, one sample in from either end so that the parabola has both sides
            int best = -1;
            double bestG = 0;
            for (int j = 2; j <= steps - 2; j++) {
                double g = profile[j + 1] - profile[j - 1];
                if (g > bestG) { bestG = g; best = j; }
            }
            if (best < 0) continue;
            double gm = profile[best] - profile[best - 2], gp = profile[best + 2] - profile[best], den = gm - 2 * bestG + gp;
            double off = den < 0 ? 0.5 * (gm - gp) / den : 0;
            double at = t0 + (best + off) * step;
            px[n] = c.cx() + dx * at;
            py[n] = c.cy() + dy * at;
            n++;
        }
        if (n < rays / 4) return null;
        // a robust circle: Kasa's fit, then again without the rays whose edge lies more than 3 robust deviations off it
        // (a highlight or a bright object at the rim, clutter beside the sphere in a real photo), twice
        boolean[] keep = new boolean[n];
        java.util.Arrays.fill(keep, true);
        Circle fit = kasa(px, py, keep, n);
        for (int round = 0; round < 2 && fit != null; round++) {
            double[] dev = new double[n];
            for (int i = 0; i < n; i++) dev[i] = Math.abs(Math.hypot(px[i] - fit.cx(), py[i] - fit.cy()) - fit.radius());
            double[] sorted = dev.clone();
            java.util.Arrays.sort(sorted);
            double limit = Math.max(0.05, 3 * 1.4826 * sorted[n / 2]);
            int kept = 0;
            for (int i = 0; i < n; i++) { keep[i] = dev[i] <= limit; if (keep[i]) kept++; }
            if (kept < rays / 4) break;
            Circle again = kasa(px, py, keep, n);
            if (again == null) break;
            fit = again;
        }
        if (fit == null) return null;
        return Math.hypot(fit.cx() - c.cx(), fit.cy() - c.cy()) < 0.2 * c.radius() && Math.abs(fit.radius() - c.radius()) < 0.2 * c.radius() ? fit : null;
    }

    /** Kasa's circle through the kept points: x² + y² + D x + E y + F = 0 by least squares; null when degenerate. */
    private static Circle kasa(double[] px, double[] py, boolean[] keep, int n) {
        double[][] a = new double[3][3];
        double[] b = new double[3];
        // about the points' mean, so the sums stay well conditioned for a small sphere far from the corner
        double mx = 0, my = 0;
        int m = 0;
        for (int i = 0; i < n; i++) if (keep[i]) { mx += px[i]; my += py[i]; m++; }
        if (m < 3) return null;
        mx /= m;
        my /= m;
        for (int i = 0; i < n; i++) {
            if (!keep[i]) continue;
            double x = px[i] - mx, y = py[i] - my;
            double[] f = {x, y, 1};
            double r = -(x * x + y * y);
            for (int u = 0; u < 3; u++) {
                b[u] += f[u] * r;
                for (int v = 0; v < 3; v++) a[u][v] += f[u] * f[v];
            }
        }
        double[] s = Flatten.solve(a, b);
        if (s == null) return null;
        double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
        return r2 > 0 ? new Circle(cx + mx, cy + my, Math.sqrt(r2)) : null;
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
