package org.treps.compose;

import java.util.List;
import org.treps.filters.EdgeDetector;
import org.treps.filters.FilterChain;
import org.treps.filters.Grayscale;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.PaintBuildup;

/** Child-JVM entry of the heavy memory test: builds a generated painting; exit 0 when it completes. */
public final class MillionStrokeBuild {
    private MillionStrokeBuild() {}

    public static void main(String[] args) {
        int strokes = Integer.parseInt(args[0]), side = Integer.parseInt(args[1]);
        FilterChain standard = new FilterChain(List.of(new Grayscale(), new EdgeDetector(), new PaintBuildup()),
                List.of(new NormalMapFilter()), 0.4);
        Surface s = SurfaceBuilder.build(SyntheticPaintings.generate(side, side, strokes, 32, 1), standard);
        System.exit(s.heightMap().width() == side ? 0 : 1);
    }
}
