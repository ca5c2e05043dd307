package org.treps.robustness;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.IntUnaryOperator;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.StrokeFileWriter;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.StrokeCursor;

/** Stroke-painting folders on disk and checks on what the robustness tests build from them. */
final class TestPaintings {
    private TestPaintings() {}

    /** The 96x64, 60-stroke synthetic painting written as a stroke folder {@code dir/name}. */
    static Path smallFolder(Path dir, String name) {
        return folder(dir, name, SyntheticPaintings.small(), 24, 2010, IntUnaryOperator.identity());
    }

    /** Writes {@code p} (made by SyntheticPaintings with {@code maxStroke}, {@code seed}); {@code atlasPixel} may alter the atlas. */
    static Path folder(Path dir, String name, Painting p, int maxStroke, long seed, IntUnaryOperator atlasPixel) {
        Path folder = dir.resolve(name);
        RgbaImage atlas = SyntheticPaintings.atlasPage(maxStroke, seed);
        int[] px = atlas.pixels().clone();
        for (int i = 0; i < px.length; i++) px[i] = atlasPixel.applyAsInt(px[i]);
        try (StrokeFileWriter w = StrokeFileWriter.create(folder, p.width(), p.height()); StrokeCursor c = p.strokes()) {
            w.colourImage(p.colour());
            w.atlasPage(0, new RgbaImage(atlas.width(), atlas.height(), px));
            while (c.hasNext()) w.stroke(c.next());
        }
        return folder;
    }

    /** Every file under {@code dir} with its bytes, to compare a folder before and after a command. */
    static Map<Path, byte[]> snapshot(Path dir) {
        Map<Path, byte[]> out = new TreeMap<>();
        try (var files = Files.walk(dir)) {
            for (Path f : (Iterable<Path>) files::iterator)
                if (Files.isRegularFile(f)) out.put(dir.relativize(f), Files.readAllBytes(f));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out;
    }

    /** Largest difference between any two heights. */
    static double heightRange(HeightMap h) {
        float lo = Float.POSITIVE_INFINITY, hi = Float.NEGATIVE_INFINITY;
        for (float v : h.data()) {
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        return hi - lo;
    }

    /** Largest deviation of any normal from (0, 0, 1). */
    static double tiltFromFlat(NormalMap n) {
        float[] d = n.data();
        double worst = 0;
        for (int i = 0; i < d.length; i += 3)
            worst = Math.max(worst, Math.max(Math.abs(d[i]), Math.max(Math.abs(d[i + 1]), Math.abs(d[i + 2] - 1))));
        return worst;
    }
}
