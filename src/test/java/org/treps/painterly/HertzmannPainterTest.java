package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.ControlPoint;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;

/** The layered algorithm on pictures whose right answer is known. */
class HertzmannPainterTest {
    /** Vertical stripes: luminance varies along x only, so the gradient is horizontal everywhere. */
    private static RgbaImage verticalStripes(int w, int h) {
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int v = (int) Math.round(128 + 100 * Math.sin(2 * Math.PI * x / 48.0));
                px[y * w + x] = 0xFF000000 | v << 16 | v << 8 | v;
            }
        return new RgbaImage(w, h, px);
    }

    @Test void strokesFollowTheNormalOfTheGradient() {
        HertzmannPainter painter = new HertzmannPainter(ColourPlanes.of(verticalStripes(192, 144)), PainterlyStyle.IMPRESSIONIST);
        double along = 0, across = 0;
        int segments = 0;
        for (BrushStroke s : painter.paint(1, 4, Integer.MAX_VALUE, Progress.NONE).strokes()) {
            List<ControlPoint> p = s.points();
            for (int i = 1; i < p.size(); i++) {
                across += Math.abs(p.get(i).x() - p.get(i - 1).x());
                along += Math.abs(p.get(i).y() - p.get(i - 1).y());
                segments++;
            }
        }
        assertThat(segments).isGreaterThan(100);
        // the gradient points along x, so its normal, and every stroke, runs along y
        assertThat(along).isGreaterThan(20 * across);
    }

    @Test void noBareCanvasIsLeft() {
        RgbaImage photo = TestPhotos.photo("coffee.jpg", 128);
        PaintCanvas canvas = new HertzmannPainter(ColourPlanes.of(photo), PainterlyStyle.IMPRESSIONIST)
                .paint(1, 2, Integer.MAX_VALUE, Progress.NONE).canvas();
        for (int i = 0; i < canvas.cover.length; i++)
            assertThat(canvas.cover[i]).as("pixel %d,%d", i % 128, i / 128).isGreaterThanOrEqualTo(PaintCanvas.COVERED);
    }

    @Test void aFlatPhotoIsPaintedFlatUpToTheBristles() {
        int[] px = new int[96 * 64];
        java.util.Arrays.fill(px, 0xFF3366AA);
        RgbaImage flat = new RgbaImage(96, 64, px);
        HertzmannPainter.Result r = new HertzmannPainter(ColourPlanes.of(flat), PainterlyStyle.IMPRESSIONIST)
                .paint(1, 2, Integer.MAX_VALUE, Progress.NONE);
        for (BrushStroke s : r.strokes()) assertThat(s.colourRgb()).isEqualTo(0x3366AA);
        // the only departure from the photo is the bristle shading, a few levels on average
        assertThat(TestPhotos.meanAbsoluteDifference(r.canvas().colour.toRgba(), flat)).isLessThan(8);
    }

    @Test void theCapCutsTheLastLayerToExactlyTheBudget() {
        HertzmannPainter painter = new HertzmannPainter(ColourPlanes.of(TestPhotos.photo("chelsea.jpg", 128)), PainterlyStyle.IMPRESSIONIST);
        HertzmannPainter.Result all = painter.paint(1, 6, Integer.MAX_VALUE, Progress.NONE);
        int cap = all.strokes().size() - 25;
        HertzmannPainter.Result cut = painter.paint(1, 6, cap, Progress.NONE);
        assertThat(cut.strokes()).hasSize(cap);
        // same seed, same plan: the cut painting is the full one's first strokes
        assertThat(cut.strokes()).isEqualTo(all.strokes().subList(0, cap));
    }
}
