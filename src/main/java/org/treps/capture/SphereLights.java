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
        // the rim mirrors the room and may read brighter than the cut: the box is the sphere less a thin ring
        return Optional.of(new Circle(bx0 + bw / 2, by0 + bh / 2, (bw + bh) / 4));
    }
}
