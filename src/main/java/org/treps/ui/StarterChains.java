package org.treps.ui;

import java.util.List;
import org.treps.filters.EdgeDetector;
import org.treps.filters.FilterChain;
import org.treps.filters.Grayscale;
import org.treps.filters.NormalMapFilter;
import org.treps.filters.PaintBuildup;
import org.treps.model.Painting;

/** The chain a freshly opened painting starts with: the seed's Standard for strokes, Simple for an image. */
final class StarterChains {
    private StarterChains() {}

    static ChainDraft forPainting(Painting p) {
        FilterChain chain = p.hasStrokes()
                ? new FilterChain(List.of(Grayscale.TYPE.defaults(), EdgeDetector.TYPE.defaults(), PaintBuildup.TYPE.defaults()),
                        List.of(NormalMapFilter.TYPE.defaults()))
                : new FilterChain(List.of(), List.of(Grayscale.TYPE.defaults(), NormalMapFilter.TYPE.defaults()));
        return ChainDraft.of(chain);
    }
}
