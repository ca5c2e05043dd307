package org.treps.painterly;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import org.treps.model.ControlPoint;
import org.treps.model.Progress;

/**
 * Hertzmann's layered painting algorithm ("Painterly rendering with curved brush strokes of multiple sizes",
 * SIGGRAPH 1998): for each brush from large to small, blur the photo, find grid cells where the canvas is
 * still too far from that reference, start a stroke at the worst pixel of each, let it follow the normal
 * of the image gradient, then paint the layer's strokes in random order. Every random choice comes from one
 * seeded generator, so a seed gives the same strokes every time.
 */
final class HertzmannPainter {
    /** Strokes rendered at once before compositing: enough to keep both cores busy, few enough to bound memory. */
    private static final int BATCH = 64;

    private final ColourPlanes photo;
    private final PainterlyStyle style;

    /** The planned strokes in paint order and the composite they make. */
    record Result(List<BrushStroke> strokes, PaintCanvas canvas) {}

    HertzmannPainter(ColourPlanes photo, PainterlyStyle style) {
        this.photo = photo;
        this.style = style;
    }

    /**
     * Brush radii in canvas pixels for this photo, each multiplied by {@code scale}, kept between one pixel
     * and half the shorter side. Brushes that come out the same size are one layer: a second pass with the
     * same brush would only repaint what the first left.
     */
    List<Double> radii(double scale) {
        double side = Math.max(photo.width, photo.height) / PainterlyStyle.REFERENCE_SIDE;
        double largest = Math.max(1.0, Math.min(photo.width, photo.height) / 2.0);
        List<Double> out = new ArrayList<>();
        for (double r : style.radii()) {
            double radius = BrushStroke.hundredths(Math.max(1.0, Math.min(largest, r * side * scale)));
            if (out.isEmpty() || radius < out.get(out.size() - 1)) out.add(radius);
        }
        return out;
    }

    /**
     * How a coarseness becomes a threshold factor: between these bounds only the error threshold moves;
     * beyond them the brushes grow or shrink. Raising the threshold first drops strokes (and paint) from the
     * fine layers, where scaling every brush up would make each stroke larger and the atlas much bigger.
     */
    static final double MIN_THRESHOLD_FACTOR = 0.25, MAX_THRESHOLD_FACTOR = 8;

    static double thresholdFactor(double coarseness) {
        return Math.max(MIN_THRESHOLD_FACTOR, Math.min(MAX_THRESHOLD_FACTOR, coarseness));
    }

    static double radiusScale(double coarseness) {
        return coarseness / thresholdFactor(coarseness);
    }

    /**
     * Paints the photo.
     *
     * @param coarseness 1 paints the style as it is; larger raises the threshold, then the brush sizes
     *                   (fewer strokes), smaller does the opposite
     * @param cap        the most strokes to keep: the last layer is cut short when the budget runs out
     */
    Result paint(double coarseness, long seed, int cap, Progress progress) {
        SplittableRandom random = new SplittableRandom(seed);
        PaintCanvas canvas = new PaintCanvas(photo.width, photo.height, photo.mean());
        List<BrushStroke> all = new ArrayList<>();
        List<Double> radii = radii(radiusScale(coarseness));
        double threshold = style.threshold() * thresholdFactor(coarseness);
        for (int layer = 0; layer < radii.size() && all.size() < cap; layer++) {
            double radius = radii.get(layer);
            ColourPlanes reference = photo.blurred(style.blurFactor() * radius);
            List<BrushStroke> strokes = planLayer(layer, layer == radii.size() - 1, radius, threshold, reference, canvas, random);
            shuffle(strokes, random);
            int keep = Math.min(strokes.size(), cap - all.size());
            List<BrushStroke> kept = strokes.subList(0, keep);
            paintInOrder(kept, canvas);
            all.addAll(kept);
            progress.update(layer + 1, radii.size());
        }
        return new Result(all, canvas);
    }

    /** Renders a batch of strokes in parallel, then composites them one by one in paint order. */
    private void paintInOrder(List<BrushStroke> strokes, PaintCanvas canvas) {
        StrokeImage[] images = new StrokeImage[Math.min(BATCH, strokes.size())];
        for (int start = 0; start < strokes.size(); start += BATCH) {
            int count = Math.min(BATCH, strokes.size() - start);
            int first = start;
            IntStream.range(0, count).parallel()
                    .forEach(k -> images[k] = StrokeRasterizer.render(strokes.get(first + k), photo.width, photo.height));
            for (int k = 0; k < count; k++) canvas.composite(images[k]);
        }
    }

    private List<BrushStroke> planLayer(int layer, boolean lastLayer, double radius, double threshold, ColourPlanes reference,
                                        PaintCanvas canvas, SplittableRandom random) {
        int w = photo.width, h = photo.height;
        float[] error = canvas.difference(reference);
        float[] luma = reference.luminance();
        int grid = Math.max(1, (int) Math.round(style.gridFactor() * radius));
        int columns = (w + grid - 1) / grid, rows = (h + grid - 1) / grid;
        // bare canvas: a stroke planned here will cover it, so later cells it reaches need no stroke of their own
        // (without this the first layer paints every pixel some thirty times over)
        boolean[] planned = new boolean[w * h];
        int[] cells = new int[columns * rows];
        for (int i = 0; i < cells.length; i++) cells[i] = i;
        // visit cells in random order so the strokes that claim bare canvas are not all from the top left
        for (int i = cells.length - 1; i > 0; i--) {
            int j = random.nextInt(i + 1), t = cells[i];
            cells[i] = cells[j];
            cells[j] = t;
        }
        List<BrushStroke> strokes = new ArrayList<>();
        for (int cell : cells) {
            int x0 = (cell % columns) * grid, y0 = (cell / columns) * grid;
            int x1 = Math.min(w, x0 + grid), y1 = Math.min(h, y0 + grid);
            double sum = 0;
            float worst = -1;
            int worstAt = -1, bare = 0;
            for (int y = y0; y < y1; y++) {
                for (int x = x0; x < x1; x++) {
                    int k = y * w + x;
                    float e = error[k];
                    if (e == Float.POSITIVE_INFINITY) {
                        if (planned[k]) continue;
                        bare++;
                    }
                    sum += e;
                    if (e > worst) {
                        worst = e;
                        worstAt = k;
                    }
                }
            }
            int area = (x1 - x0) * (y1 - y0);
            // a sliver of bare canvas left between big strokes is the next brush's job, unless this is the last brush
            if (bare > 0 && bare * 2 < area && !lastLayer) {
                sum = 0;
                worst = -1;
                for (int y = y0; y < y1; y++) {
                    for (int x = x0; x < x1; x++) {
                        float e = error[y * w + x];
                        if (e == Float.POSITIVE_INFINITY) continue;
                        sum += e;
                        if (e > worst) {
                            worst = e;
                            worstAt = y * w + x;
                        }
                    }
                }
                if (worst < 0) continue;
            }
            double areaError = sum / area;
            if (!(areaError > threshold)) continue;
            int start = worstAt;
            // on bare canvas every pixel is infinitely wrong; start at a random bare pixel, not always the first
            if (worst == Float.POSITIVE_INFINITY) start = nthBare(error, planned, x0, y0, x1, y1, random.nextInt(bare));
            BrushStroke stroke = trace(layer, radius, start % w, start / w, reference, luma, error, planned, random);
            if (bare > 0) markPlanned(stroke, planned);
            strokes.add(stroke);
        }
        return strokes;
    }

    private int nthBare(float[] error, boolean[] planned, int x0, int y0, int x1, int y1, int n) {
        int w = photo.width;
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                int k = y * w + x;
                if (error[k] == Float.POSITIVE_INFINITY && !planned[k] && n-- == 0) return k;
            }
        }
        throw new IllegalStateException("no bare pixel left in the cell");
    }

    /** Marks the pixels well inside the stroke (within its local radius; the soft rim may stay bare, and the next brush fills it). */
    private void markPlanned(BrushStroke stroke, boolean[] planned) {
        int w = photo.width, h = photo.height;
        StrokeRasterizer.Path p = StrokeRasterizer.path(stroke);
        for (int i = 0; i < p.count(); i++) {
            float r = p.radius()[i], cx = p.x()[i], cy = p.y()[i];
            int xa = Math.max(0, (int) (cx - r)), xb = Math.min(w - 1, (int) (cx + r));
            int ya = Math.max(0, (int) (cy - r)), yb = Math.min(h - 1, (int) (cy + r));
            for (int y = ya; y <= yb; y++) {
                float dy = y + 0.5f - cy;
                for (int x = xa; x <= xb; x++) {
                    float dx = x + 0.5f - cx;
                    if (dx * dx + dy * dy <= r * r) planned[y * w + x] = true;
                }
            }
        }
    }

    /** Hertzmann's makeSplineStroke: walk along the gradient normal until the colour stops matching. */
    private BrushStroke trace(int layer, double radius, int startX, int startY, ColourPlanes ref, float[] luma,
                              float[] error, boolean[] planned, SplittableRandom random) {
        int w = photo.width, h = photo.height;
        int start = startY * w + startX;
        float cr = ref.r[start], cg = ref.g[start], cb = ref.b[start];
        List<double[]> path = new ArrayList<>();
        double x = startX + 0.5, y = startY + 0.5;
        path.add(new double[] {x, y});
        double lastDx = 0, lastDy = 0;
        if (style.maxLength() == 0) {
            // a dab: one short touch along the stroke direction
            double[] g = gradient(luma, startX, startY);
            double mag = StrictMath.hypot(g[0], g[1]);
            double dx = mag > 1e-3 ? -g[1] / mag : 1, dy = mag > 1e-3 ? g[0] / mag : 0;
            path.add(inside(x + 0.5 * radius * dx, y + 0.5 * radius * dy));
        }
        for (int i = 1; i <= style.maxLength(); i++) {
            int ix = (int) x, iy = (int) y, k = iy * w + ix;
            if (i > style.minLength()) {
                // bare canvas that an earlier stroke of this layer already claims counts as painted
                if (planned[k]) break;
                float dr = ref.r[k] - cr, dg = ref.g[k] - cg, db = ref.b[k] - cb;
                // stop once the canvas already matches the reference here better than this stroke's colour would
                if (error[k] < Math.sqrt(dr * dr + dg * dg + db * db)) break;
            }
            double[] g = gradient(luma, ix, iy);
            double mag = StrictMath.hypot(g[0], g[1]);
            if (mag < 1e-3) break;
            double dx = -g[1] / mag, dy = g[0] / mag;
            if (lastDx * dx + lastDy * dy < 0) {
                dx = -dx;
                dy = -dy;
            }
            dx = style.curvature() * dx + (1 - style.curvature()) * lastDx;
            dy = style.curvature() * dy + (1 - style.curvature()) * lastDy;
            double len = StrictMath.hypot(dx, dy);
            if (len < 1e-9) break;
            dx /= len;
            dy /= len;
            double nx = x + radius * dx, ny = y + radius * dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) break;
            x = nx;
            y = ny;
            lastDx = dx;
            lastDy = dy;
            path.add(new double[] {x, y});
        }
        int colour = jitter(ColourPlanes.level(cr), ColourPlanes.level(cg), ColourPlanes.level(cb), random);
        return new BrushStroke(layer, radius, colour, style.opacity(), withPressure(path), random.nextLong());
    }

    private double[] inside(double x, double y) {
        return new double[] {Math.max(0, Math.min(photo.width - 0.01, x)), Math.max(0, Math.min(photo.height - 0.01, y))};
    }

    /** Pressure rises from 0.7 at the ends to 1 in the middle, so strokes taper like a loaded brush. */
    private static List<ControlPoint> withPressure(List<double[]> path) {
        int n = path.size();
        List<ControlPoint> points = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            double p = n == 1 ? 1 : 0.7 + 0.3 * StrictMath.sin(StrictMath.PI * (i + 0.5) / n);
            double[] xy = path.get(i);
            points.add(new ControlPoint(BrushStroke.hundredths(xy[0]), BrushStroke.hundredths(xy[1]), BrushStroke.hundredths(p)));
        }
        return points;
    }

    /** Sobel gradient of the luminance at a pixel, edges clamped. */
    private double[] gradient(float[] l, int x, int y) {
        int w = photo.width, h = photo.height;
        int xm = Math.max(0, x - 1), xp = Math.min(w - 1, x + 1), ym = Math.max(0, y - 1) * w, yp = Math.min(h - 1, y + 1) * w;
        int yc = y * w;
        double gx = (l[ym + xp] + 2 * l[yc + xp] + l[yp + xp]) - (l[ym + xm] + 2 * l[yc + xm] + l[yp + xm]);
        double gy = (l[yp + xm] + 2 * l[yp + x] + l[yp + xp]) - (l[ym + xm] + 2 * l[ym + x] + l[ym + xp]);
        return new double[] {gx, gy};
    }

    private int jitter(int r, int g, int b, SplittableRandom random) {
        if (!style.hasJitter()) return r << 16 | g << 8 | b;
        float[] hsv = Hsv.fromRgb(r, g, b);
        hsv[0] += (float) ((random.nextDouble() - 0.5) * style.hueJitter());
        hsv[1] += (float) ((random.nextDouble() - 0.5) * style.saturationJitter());
        hsv[2] += (float) ((random.nextDouble() - 0.5) * style.valueJitter());
        return Hsv.toRgb(hsv[0], hsv[1], hsv[2]);
    }

    private static void shuffle(List<BrushStroke> list, SplittableRandom random) {
        for (int i = list.size() - 1; i > 0; i--) {
            int j = random.nextInt(i + 1);
            BrushStroke t = list.get(i);
            list.set(i, list.get(j));
            list.set(j, t);
        }
    }
}
