package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.treps.model.ControlPoint;

/** Stroke images: coverage against the analytic brush shape, and bristle ridges running along the stroke. */
class StrokeRasterizerTest {
    private static final int W = 160, H = 160;

    /** A straight stroke through the canvas centre at {@code degrees}, full pressure. */
    private static BrushStroke straight(double degrees, double length, double radius, long seed) {
        double dx = Math.cos(Math.toRadians(degrees)), dy = Math.sin(Math.toRadians(degrees));
        List<ControlPoint> pts = new ArrayList<>();
        int n = 5;
        for (int i = 0; i < n; i++) {
            double t = (i / (n - 1.0) - 0.5) * length;
            pts.add(new ControlPoint(80 + t * dx, 80 + t * dy, 1));
        }
        return new BrushStroke(0, radius, 0x808080, 1, pts, seed);
    }

    @Test void coverageOfAStraightStrokeIsTheAreaOfItsCapsule() {
        double radius = 9, length = 80;
        StrokeImage img = StrokeRasterizer.render(straight(0, length, radius, 1), W, H);
        double covered = 0;
        for (int p : img.argb()) covered += (p >>> 24) / 255.0;
        // the soft edge is centred on the brush radius, so it adds as much coverage outside as it takes inside
        double capsule = Math.PI * radius * radius + 2 * radius * length;
        assertThat(covered).isCloseTo(capsule, within(0.02 * capsule));
    }

    @Test void centreIsFullyCoveredAndBeyondTheSoftEdgeIsEmpty() {
        double radius = 9;
        StrokeImage img = StrokeRasterizer.render(straight(0, 80, radius, 1), W, H);
        float soft = StrokeRasterizer.softEdge(radius);
        for (int y = 0; y < img.height(); y++) {
            double distance = Math.abs(img.y() + y + 0.5 - 80);
            int alpha = img.argb()[y * img.width() + img.width() / 2] >>> 24;
            if (distance < radius - soft / 2) assertThat(alpha).as("row %d", y).isEqualTo(255);
            if (distance > radius + soft / 2) assertThat(alpha).as("row %d", y).isZero();
        }
    }

    @Test void opacityScalesCoverage() {
        BrushStroke s = straight(0, 40, 6, 1);
        BrushStroke half = new BrushStroke(0, 6, 0x808080, 0.5, s.points(), 1);
        int max = 0;
        for (int p : StrokeRasterizer.render(half, W, H).argb()) max = Math.max(max, p >>> 24);
        assertThat(max).isEqualTo(128);
    }

    @Test void renderingIsRepeatableAndTheSeedOnlyChangesTheTexture() {
        StrokeImage a = StrokeRasterizer.render(straight(20, 90, 8, 7), W, H);
        StrokeImage b = StrokeRasterizer.render(straight(20, 90, 8, 7), W, H);
        StrokeImage c = StrokeRasterizer.render(straight(20, 90, 8, 8), W, H);
        assertThat(b.argb()).isEqualTo(a.argb());
        assertThat(c.argb()).isNotEqualTo(a.argb());
        for (int i = 0; i < a.argb().length; i++) assertThat(c.argb()[i] >>> 24).isEqualTo(a.argb()[i] >>> 24);
    }

    @ParameterizedTest @ValueSource(doubles = {0, 30, 90, 135})
    void bristleRidgesRunAlongTheStroke(double degrees) {
        StrokeImage img = StrokeRasterizer.render(straight(degrees, 100, 12, 3), W, H);
        float[] luma = TestPhotos.luminance(img.toRgba());
        double dx = Math.cos(Math.toRadians(degrees)), dy = Math.sin(Math.toRadians(degrees));
        double along = 0, across = 0;
        int n = 0;
        for (int y = 1; y < img.height() - 1; y++) {
            for (int x = 1; x < img.width() - 1; x++) {
                if (!interior(img, x, y)) continue;
                int k = y * img.width() + x;
                double gx = (luma[k + 1] - luma[k - 1]) / 2, gy = (luma[k + img.width()] - luma[k - img.width()]) / 2;
                along += Math.abs(gx * dx + gy * dy);
                across += Math.abs(-gx * dy + gy * dx);
                n++;
            }
        }
        assertThat(n).isGreaterThan(1000);
        // ridges parallel to the stroke: luminance changes across it, hardly along it; a flat brush gives 0 both ways
        assertThat(across / n).as("mean gradient across").isGreaterThan(3);
        assertThat(across).isGreaterThan(3 * along);
    }

    /** Fully covered, and so are its eight neighbours: away from the soft edge, whose alpha ramp is not texture. */
    static boolean interior(StrokeImage img, int x, int y) {
        for (int j = -1; j <= 1; j++)
            for (int i = -1; i <= 1; i++)
                if (img.argb()[(y + j) * img.width() + x + i] >>> 24 != 255) return false;
        return true;
    }

    @Test void aStrokeHangingOverTheEdgeIsClippedToTheCanvas() {
        BrushStroke s = new BrushStroke(0, 10, 0x808080, 1, List.of(new ControlPoint(2, 3, 1), new ControlPoint(30, 3, 1)), 1);
        StrokeImage img = StrokeRasterizer.render(s, 40, 40);
        assertThat(img.x()).isZero();
        assertThat(img.y()).isZero();
        assertThat(img.x() + img.width()).isLessThanOrEqualTo(40);
        assertThat(img.argb()[3 * img.width() + 2] >>> 24).isEqualTo(255);
    }
}
