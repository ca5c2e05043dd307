package org.treps.ui;

import org.treps.io.chain.ChainPresets;
import org.treps.model.Painting;

/** The chain a freshly opened painting starts with: the seed's Standard for strokes, Simple for an image. */
final class StarterChains {
    private StarterChains() {}

    static ChainDraft forPainting(Painting p) {
        return ChainDraft.of(ChainPresets.load(isStrokePainting(p) ? "standard" : "simple"));
    }

    /**
     * A stroke file counts even with no strokes in it: it is an unpainted canvas, and the image
     * chain would turn its colour image's brightness into relief (monkey test 2).
     */
    static boolean isStrokePainting(Painting p) {
        return !p.isPlainImage();
    }
}
