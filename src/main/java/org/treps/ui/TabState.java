package org.treps.ui;

import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

/**
 * The undoable part of a tab: the chain being edited and imported maps that stand in for built ones
 * (null: use the build). Maps compare by identity, so comparing two states never compares pixels and
 * an undo step holds a reference to a map, never a copy.
 */
record TabState(ChainDraft chain, HeightMap importedHeight, NormalMap importedNormal) {
    static TabState of(ChainDraft chain) { return new TabState(chain, null, null); }

    TabState withChain(ChainDraft c) { return new TabState(c, importedHeight, importedNormal); }

    TabState withHeight(HeightMap h) { return new TabState(chain, h, importedNormal); }

    TabState withNormal(NormalMap n) { return new TabState(chain, importedHeight, n); }

    @Override public boolean equals(Object o) {
        return o instanceof TabState s && s.chain.equals(chain) && s.importedHeight == importedHeight && s.importedNormal == importedNormal;
    }

    @Override public int hashCode() {
        return chain.hashCode() * 31 + System.identityHashCode(importedHeight) * 17 + System.identityHashCode(importedNormal);
    }
}
