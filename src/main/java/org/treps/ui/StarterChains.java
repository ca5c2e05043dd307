package org.treps.ui;

import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;

/** The chain a freshly opened painting starts with: the seed's Standard for strokes, Simple for an image. */
final class StarterChains {
    private StarterChains() {}

    static ChainDraft forPainting(Painting p) {
        return ChainDraft.of(ChainPresets.load(p.hasStrokes() ? "standard" : "simple"));
    }
}
