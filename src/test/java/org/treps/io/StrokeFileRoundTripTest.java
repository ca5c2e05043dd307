package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.ControlPoint;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.SimpleStroke;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeCursor;
import org.treps.model.StrokeImageSource;

class StrokeFileRoundTripTest {
    @TempDir Path dir;

    @Test void writeThenReadGivesEqualStrokesImagesAndCounts() {
        SamplePaintings sample = SamplePaintings.random(42, 120, 90, 3, 64, 300);
        Path folder = sample.writeTo(dir.resolve("p"), false);

        Painting read = PaintingFiles.open(folder);

        assertThat(read.width()).isEqualTo(120);
        assertThat(read.height()).isEqualTo(90);
        assertThat(read.colour()).isEqualTo(sample.colour);
        assertThat(read.strokeCount()).isEqualTo(300);
        long smooth = sample.strokes.stream().filter(s -> s instanceof SmoothStroke).count();
        assertThat(read.stats().smoothStrokes()).isEqualTo((int) smooth);
        assertThat(read.stats().simpleStrokes()).isEqualTo(300 - (int) smooth);
        assertThat(read.stats().atlasPages()).isEqualTo(3);
        assertThat(read.stats().layers()).containsExactly(0, 1, 2);
        List<Stroke> got = readAll(read);
        assertThat(got).isEqualTo(sample.strokes);
        for (int i = 0; i < got.size(); i++) assertThat(got.get(i).image()).isEqualTo(sample.strokes.get(i).image());
    }

    @Test void atlasDeclaredAfterItsStrokesReadsTheSame() {
        SamplePaintings sample = SamplePaintings.random(7, 50, 40, 2, 48, 40);
        Painting read = PaintingFiles.open(sample.writeTo(dir.resolve("late"), true).resolve("painting.xml"));
        List<Stroke> got = readAll(read);
        assertThat(got).isEqualTo(sample.strokes);
        for (int i = 0; i < got.size(); i++) assertThat(got.get(i).image()).isEqualTo(sample.strokes.get(i).image());
    }

    @Test void eachOpenStartsAgainFromTheFirstStroke() {
        SamplePaintings sample = SamplePaintings.random(3, 30, 30, 1, 32, 10);
        Painting read = PaintingFiles.open(sample.writeTo(dir.resolve("twice"), false));
        assertThat(readAll(read)).isEqualTo(readAll(read)).hasSize(10);
    }

    @Test void extremeValuesSurviveTheRoundTrip() {
        RgbaImage page = SamplePaintings.noise(new java.util.Random(8), 8, 8);
        StrokeImageSource images = StrokeImageSource.inMemory(List.of(page));
        List<Stroke> strokes = List.of(
                new SimpleStroke(new Placement(Integer.MAX_VALUE, 0, Integer.MIN_VALUE, Integer.MAX_VALUE, 8, 8, 0, 0, 0, 65535), images),
                new SmoothStroke(new Placement(0, 1, -3, -4, 1, 1, 0, 7, 7, 0), images, 0x000000, 0.0,
                        List.of(new ControlPoint(0.1 + 0.2, -1e-300, 0.0), new ControlPoint(1e300, Math.PI, 1.0))),
                new SmoothStroke(new Placement(1, 2, 0, 0, 2, 3, 0, 6, 5, Stroke.NO_LAYER), images, 0xFFFFFF, 1234.5678,
                        List.of(new ControlPoint(-0.0, 5, 0.3333333333333333))));
        Path folder = dir.resolve("extremes");
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, 1, 1)) {
            w.colourImage(new RgbaImage(1, 1));
            for (Stroke st : strokes) w.stroke(st);
            w.atlasPage(0, page);
        }
        List<Stroke> got = readAll(PaintingFiles.open(folder));
        assertThat(got).isEqualTo(strokes);
        assertThat(got.get(2).image()).isEqualTo(StrokeImageSource.crop(page, 6, 5, 2, 3));
    }

    @Test void aStrokeFileUnderAnotherNameIsRecognisedByItsContent() throws Exception {
        SamplePaintings sample = SamplePaintings.random(5, 20, 20, 1, 16, 4);
        Path folder = sample.writeTo(dir.resolve("renamed"), false);
        Path other = java.nio.file.Files.copy(folder.resolve("painting.xml"), folder.resolve("strokes.list"));
        assertThat(readAll(PaintingFiles.open(other))).isEqualTo(sample.strokes);
    }

    @Test void strokeImagesOfOneCursorMayBeReadFromSeveralThreads() throws Exception {
        SamplePaintings sample = SamplePaintings.random(9, 64, 64, 4, 64, 400);
        Painting read = PaintingFiles.open(sample.writeTo(dir.resolve("threads"), false));
        List<Stroke> got = readAll(read);
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(4);
        try {
            List<java.util.concurrent.Future<RgbaImage>> images = new ArrayList<>();
            for (Stroke st : got) images.add(pool.submit(st::image));
            for (int i = 0; i < got.size(); i++) assertThat(images.get(i).get()).isEqualTo(sample.strokes.get(i).image());
        } finally {
            pool.shutdownNow();
        }
    }

    @Test void progressCountsTheBytesOfPaintingXmlUpToItsSize() throws Exception {
        SamplePaintings sample = SamplePaintings.random(12, 40, 40, 1, 32, 5000);
        Path folder = sample.writeTo(dir.resolve("progress"), false);
        long size = java.nio.file.Files.size(folder.resolve("painting.xml"));
        List<long[]> updates = new ArrayList<>();
        PaintingFiles.open(folder, (done, total) -> updates.add(new long[] {done, total}));
        assertThat(updates.size()).isGreaterThan(1);
        for (int i = 1; i < updates.size(); i++) assertThat(updates.get(i)[0]).isGreaterThanOrEqualTo(updates.get(i - 1)[0]);
        assertThat(updates.get(updates.size() - 1)).containsExactly(size, size);
    }

    static List<Stroke> readAll(Painting p) {
        List<Stroke> out = new ArrayList<>();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) out.add(c.next());
        }
        return out;
    }
}
