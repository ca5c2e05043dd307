package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.Painting;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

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

    static List<Stroke> readAll(Painting p) {
        List<Stroke> out = new ArrayList<>();
        try (StrokeCursor c = p.strokes()) {
            while (c.hasNext()) out.add(c.next());
        }
        return out;
    }
}
