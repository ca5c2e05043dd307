package org.treps.bench.compose;

import java.nio.file.Path;
import org.treps.compose.SyntheticPaintings;
import org.treps.io.StrokeFileWriter;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.model.StrokeCursor;

/**
 * Writes {@code KmHeapTest}'s seeded painting as a stroke folder, for measuring a real {@code ./treps build} of it:
 * {@code SyntheticPaintings.generate(SIDE, SIDE, STROKES, 64, 26)}, with a blank painting.png (a build with
 * {@code --colour} composites its own). Run:
 * {@code java -cp target/classes:target/test-classes:$(cat cp.txt) org.treps.bench.compose.SyntheticPaintingFolder FOLDER [SIDE] [STROKES]}
 * (default 4096 and 12,000).
 */
public final class SyntheticPaintingFolder {
    private SyntheticPaintingFolder() {}

    public static void main(String[] args) {
        int side = args.length > 1 ? Integer.parseInt(args[1]) : 4096, strokes = args.length > 2 ? Integer.parseInt(args[2]) : 12_000;
        Painting p = SyntheticPaintings.generate(side, side, strokes, 64, 26);
        try (StrokeFileWriter w = StrokeFileWriter.create(Path.of(args[0]), side, side); StrokeCursor c = p.strokes()) {
            w.colourImage(new RgbaImage(side, side));
            w.atlasPage(0, SyntheticPaintings.atlasPage(64, 26));
            while (c.hasNext()) w.stroke(c.next());
        }
    }
}
