package org.treps.painterly;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import org.treps.io.StrokeFileWriter;
import org.treps.model.BadInputException;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;

/**
 * Turns a photo into a stroke painting folder in format v1 (docs/stroke-format.md): Hertzmann-style
 * layered strokes, each rendered into its own RGBA image, packed into atlas pages, with the composite as
 * painting.png. The same photo, settings and seed give byte-identical files.
 */
public final class PainterlyRenderer {
    /** Atlas page side; 2048 is a texture size every GL implementation takes. */
    public static final int ATLAS_SIDE = 2048;

    /**
     * @param targetStrokes aim for this many strokes (never more), or 0 for the style's own brush sizes
     */
    public record Settings(PainterlyStyle style, int targetStrokes, long seed) {
        public Settings {
            if (style == null) throw new IllegalArgumentException("style is required");
            if (targetStrokes < 0) throw new IllegalArgumentException("stroke target must be >= 0, was " + targetStrokes);
        }
    }

    /** What was written. {@code radii} are the brush radii used, per layer, in canvas pixels. */
    public record Summary(int width, int height, int strokes, int atlasPages, List<Double> radii) {}

    private PainterlyRenderer() {}

    /** Paints {@code photo} (not modified) into {@code folder}, which is created when missing. */
    public static Summary paint(RgbaImage photo, Settings settings, Path folder, Progress progress) {
        int w = photo.width(), h = photo.height();
        ColourPlanes planes = ColourPlanes.of(photo);
        HertzmannPainter painter = new HertzmannPainter(planes, settings.style());
        // planning takes about 70% of the time when a stroke target needs several runs, the atlas the rest
        HertzmannPainter.Result plan = settings.targetStrokes() > 0
                ? StrokeBudget.fit(painter, settings.targetStrokes(), settings.seed(), f -> progress.update(Math.round(70 * f), 100))
                : painter.paint(1, settings.seed(), Integer.MAX_VALUE, (d, t) -> progress.update(70 * d / t, 100));
        progress.update(70, 100);
        List<BrushStroke> strokes = plan.strokes();
        if (strokes.isEmpty()) throw new BadInputException("the painter made no strokes for this photo");
        int n = strokes.size();
        int[][] boxes = new int[n][];
        int[] widths = new int[n], heights = new int[n];
        for (int i = 0; i < n; i++) {
            boxes[i] = StrokeRasterizer.bounds(strokes.get(i), w, h);
            widths[i] = boxes[i][2];
            heights[i] = boxes[i][3];
        }
        ShelfPacker.Layout layout = ShelfPacker.pack(widths, heights, ATLAS_SIDE);
        StrokeFileWriter writer = StrokeFileWriter.create(folder, w, h);
        try {
            writeAtlas(writer, strokes, layout, w, h, done -> progress.update(70 + 30L * done / n, 100));
            for (int i = 0; i < n; i++) writer.stroke(record(i, strokes.get(i), boxes[i], layout, w, h));
            writer.colourImage(plan.canvas().colour.toRgba());
        } catch (RuntimeException | Error e) {
            // a half-written painting must not replace a previous painting.xml
            writer.abort();
            throw e;
        }
        writer.close();
        progress.update(100, 100);
        List<Double> radii = new ArrayList<>();
        for (BrushStroke s : strokes) if (!radii.contains(s.radius())) radii.add(s.radius());
        return new Summary(w, h, n, layout.pages(), List.copyOf(radii));
    }

    private static void writeAtlas(StrokeFileWriter writer, List<BrushStroke> strokes, ShelfPacker.Layout layout,
                                   int w, int h, java.util.function.IntConsumer done) {
        int n = strokes.size();
        List<List<Integer>> members = new ArrayList<>();
        for (int p = 0; p < layout.pages(); p++) members.add(new ArrayList<>());
        for (int i = 0; i < n; i++) members.get(layout.page()[i]).add(i);
        int finished = 0;
        for (int p = 0; p < layout.pages(); p++) {
            int[] size = layout.pageSizes().get(p);
            int pageW = size[0];
            int[] pixels = new int[pageW * size[1]];
            List<Integer> onPage = members.get(p);
            // each stroke owns its own rectangle of the page, so rendering them in parallel is still deterministic
            IntStream.range(0, onPage.size()).parallel().forEach(k -> {
                int i = onPage.get(k);
                StrokeImage img = StrokeRasterizer.render(strokes.get(i), w, h);
                for (int row = 0; row < img.height(); row++)
                    System.arraycopy(img.argb(), row * img.width(), pixels, (layout.y()[i] + row) * pageW + layout.x()[i], img.width());
            });
            writer.atlasPage(p, new RgbaImage(pageW, size[1], pixels));
            finished += onPage.size();
            done.accept(finished);
        }
    }

    private static Stroke record(int index, BrushStroke s, int[] box, ShelfPacker.Layout layout, int w, int h) {
        Stroke.Placement at = new Stroke.Placement(index, index, box[0], box[1], box[2], box[3],
                layout.page()[index], layout.x()[index], layout.y()[index], s.layer());
        return new SmoothStroke(at, stroke -> StrokeRasterizer.render(s, w, h).toRgba(), s.colourRgb(),
                BrushStroke.hundredths(2 * s.radius()), s.points());
    }

    /** {@code photo} scaled to {@code width} pixels wide, the aspect ratio kept; the photo itself when already that wide. */
    public static RgbaImage resize(RgbaImage photo, int width) {
        if (width == photo.width()) return photo;
        int height = Math.max(1, (int) Math.round((double) photo.height() * width / photo.width()));
        return ColourPlanes.of(photo).resized(width, height).toRgba();
    }
}
