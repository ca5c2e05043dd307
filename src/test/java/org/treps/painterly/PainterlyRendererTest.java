package org.treps.painterly;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.ImageFiles;
import org.treps.io.PaintingFiles;
import org.treps.model.ControlPoint;
import org.treps.model.Painting;
import org.treps.model.Progress;
import org.treps.model.RgbaImage;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/** The painter end to end: a photo in, a stroke painting folder out, read back with the format's own reader. */
class PainterlyRendererTest {
    @TempDir static Path dir;
    static RgbaImage photo;
    static Path folder;
    static PainterlyRenderer.Summary summary;

    @BeforeAll static void paintOnce() {
        photo = TestPhotos.photo("astronaut.jpg", 160);
        folder = dir.resolve("astronaut");
        summary = PainterlyRenderer.paint(photo, settings(400, 42), folder, Progress.NONE);
    }

    @Test void writesAPaintingTheReaderAccepts() {
        Painting p = PaintingFiles.open(folder);
        assertThat(p.width()).isEqualTo(160);
        assertThat(p.height()).isEqualTo(120);
        assertThat(p.strokeCount()).isEqualTo(summary.strokes());
        assertThat(p.stats().smoothStrokes()).isEqualTo(summary.strokes());
        assertThat(p.stats().atlasPages()).isEqualTo(summary.atlasPages());
        assertThat(p.stats().layers()).hasSize(summary.radii().size()).allMatch(l -> l >= 0 && l < summary.radii().size());
        assertThat(p.colour()).isEqualTo(ImageFiles.read(folder.resolve("painting.png")));
    }

    @Test void strokesAreWellFormedAndInPaintOrderByLayer() {
        int previousLayer = 0, index = 0;
        try (StrokeCursor cursor = PaintingFiles.open(folder).strokes()) {
            while (cursor.hasNext()) {
                SmoothStroke s = (SmoothStroke) cursor.next();
                assertThat(s.index()).isEqualTo(index++);
                // layers are painted large brush first, so the layer never goes down along the paint order
                assertThat(s.layer()).isGreaterThanOrEqualTo(previousLayer);
                previousLayer = s.layer();
                assertThat(s.brushSize()).isEqualTo(2 * summary.radii().get(s.layer()));
                assertThat(s.x()).isGreaterThanOrEqualTo(0);
                assertThat(s.y()).isGreaterThanOrEqualTo(0);
                assertThat(s.x() + s.width()).isLessThanOrEqualTo(160);
                assertThat(s.y() + s.height()).isLessThanOrEqualTo(120);
                for (ControlPoint c : s.points()) {
                    assertThat(c.x()).isBetween((double) s.x(), (double) s.x() + s.width());
                    assertThat(c.y()).isBetween((double) s.y(), (double) s.y() + s.height());
                }
                RgbaImage img = s.image();
                assertThat(maxAlpha(img)).as("stroke %d has paint", s.id()).isEqualTo(255);
            }
        }
        assertThat(index).isEqualTo(summary.strokes());
    }

    @Test void strokeImagesReadBackCarryRidgeTexture() {
        int large = 0, textured = 0;
        try (StrokeCursor cursor = PaintingFiles.open(folder).strokes()) {
            while (cursor.hasNext()) {
                Stroke s = cursor.next();
                StrokeImage img = new StrokeImage(s.x(), s.y(), s.width(), s.height(), s.image().pixels());
                float[] luma = TestPhotos.luminance(s.image());
                double response = 0;
                int n = 0;
                for (int y = 1; y < img.height() - 1; y++) {
                    for (int x = 1; x < img.width() - 1; x++) {
                        if (!StrokeRasterizerTest.interior(img, x, y)) continue;
                        int k = y * img.width() + x;
                        response += Math.hypot(luma[k + 1] - luma[k - 1], luma[k + img.width()] - luma[k - img.width()]) / 2;
                        n++;
                    }
                }
                if (n < 100) continue;
                large++;
                // a flat-coloured stroke would give 0 here; bristles several levels deep give a few levels per pixel
                if (response / n > 2) textured++;
            }
        }
        assertThat(large).isGreaterThan(20);
        assertThat(textured).isGreaterThanOrEqualTo((int) Math.ceil(0.95 * large));
    }

    @Test void strokesReadBackCompositeToPaintingPng() {
        // the stroke images as stored (atlas PNGs and placements), laid over the ground in paint order,
        // must give exactly the colour image the painter wrote: nothing is lost between canvas and file
        PaintCanvas canvas = new PaintCanvas(photo.width(), photo.height(), ColourPlanes.of(photo).mean());
        Painting p = PaintingFiles.open(folder);
        try (StrokeCursor cursor = p.strokes()) {
            while (cursor.hasNext()) {
                Stroke s = cursor.next();
                canvas.composite(new StrokeImage(s.x(), s.y(), s.width(), s.height(), s.image().pixels()));
            }
        }
        assertThat(canvas.colour.toRgba()).isEqualTo(p.colour());
    }

    @Test void compositeResemblesThePhoto() {
        RgbaImage painted = ImageFiles.read(folder.resolve("painting.png"));
        double error = TestPhotos.meanAbsoluteDifference(painted, photo);
        double flat = TestPhotos.meanAbsoluteDifference(TestPhotos.meanColour(photo), photo);
        // A canvas of the photo's mean colour is the painting that knows nothing of the picture (64 levels
        // here). 400 strokes on 160x120 follow the face, suit, flag and rocket, so they must halve that error;
        // they cannot reach zero: the bristle shading alone moves a pixel by about 5 levels, and a brush
        // several pixels wide cannot draw the finest detail. Measured: 0.37 of the flat error.
        assertThat(error).isLessThan(0.5 * flat);
    }

    @Test void moreStrokesComeCloserToThePhoto() {
        double previous = Double.MAX_VALUE;
        for (int strokes : new int[] {100, 400, 1600}) {
            PainterlyRenderer.Summary s = PainterlyRenderer.paint(photo, settings(strokes, 42), dir.resolve("n" + strokes), Progress.NONE);
            double error = TestPhotos.meanAbsoluteDifference(ImageFiles.read(dir.resolve("n" + strokes).resolve("painting.png")), photo);
            assertThat(error).as("%d strokes", s.strokes()).isLessThan(previous);
            previous = error;
        }
    }

    @Test void sameSeedGivesIdenticalFilesAndAnotherSeedDoesNot() throws IOException {
        Path again = dir.resolve("again"), other = dir.resolve("other");
        PainterlyRenderer.paint(photo, settings(400, 42), again, Progress.NONE);
        PainterlyRenderer.paint(photo, settings(400, 43), other, Progress.NONE);
        TreeMap<String, byte[]> first = contents(folder), second = contents(again), third = contents(other);
        assertThat(second.keySet()).isEqualTo(first.keySet());
        for (String name : first.keySet()) assertThat(second.get(name)).as(name).isEqualTo(first.get(name));
        assertThat(third.get("painting.xml")).isNotEqualTo(first.get("painting.xml"));
        assertThat(third.get("painting.png")).isNotEqualTo(first.get("painting.png"));
    }

    @Test void strokeCountStaysAtOrJustBelowTheTarget() {
        RgbaImage small = TestPhotos.photo("coffee.jpg", 128);
        for (int target : new int[] {60, 250, 900}) {
            PainterlyRenderer.Summary s = PainterlyRenderer.paint(small,
                    new PainterlyRenderer.Settings(PainterlyStyle.IMPRESSIONIST, target, 5), dir.resolve("count-" + target), Progress.NONE);
            assertThat(s.strokes()).as("target %d", target).isLessThanOrEqualTo(target)
                    .isGreaterThanOrEqualTo((int) Math.ceil(StrokeBudget.CLOSE_ENOUGH * target));
            assertThat(PaintingFiles.open(dir.resolve("count-" + target)).strokeCount()).isEqualTo(s.strokes());
        }
    }

    @Test void everyStylePaints() {
        RgbaImage small = TestPhotos.photo("coffee.jpg", 96);
        for (PainterlyStyle style : PainterlyStyle.PRESETS) {
            Path out = dir.resolve("style-" + style.name());
            PainterlyRenderer.Summary s = PainterlyRenderer.paint(small, new PainterlyRenderer.Settings(style, 0, 3), out, Progress.NONE);
            assertThat(s.radii()).as(style.name()).isNotEmpty().hasSizeLessThanOrEqualTo(style.radii().size())
                    .isSortedAccordingTo((a, b) -> Double.compare(b, a)).doesNotHaveDuplicates();
            Painting p = PaintingFiles.open(out);
            assertThat(p.strokeCount()).isEqualTo(s.strokes());
            double error = TestPhotos.meanAbsoluteDifference(p.colour(), small);
            assertThat(error).as(style.name()).isLessThan(TestPhotos.meanAbsoluteDifference(TestPhotos.meanColour(small), small));
        }
    }

    private static PainterlyRenderer.Settings settings(int strokes, long seed) {
        return new PainterlyRenderer.Settings(PainterlyStyle.IMPRESSIONIST, strokes, seed);
    }

    private static int maxAlpha(RgbaImage img) {
        int max = 0;
        for (int px : img.pixels()) max = Math.max(max, px >>> 24);
        return max;
    }

    private static TreeMap<String, byte[]> contents(Path folder) throws IOException {
        TreeMap<String, byte[]> out = new TreeMap<>();
        List<Path> files = new ArrayList<>();
        try (Stream<Path> s = Files.list(folder)) {
            s.forEach(files::add);
        }
        for (Path f : files) out.put(f.getFileName().toString(), Files.readAllBytes(f));
        return out;
    }
}
