package org.treps.cli;

import java.util.Iterator;
import org.treps.io.chain.ChainPresets;

/** The chain presets, as shell completion offers them after --chain (a file name completes as a file). */
final class PresetNames implements Iterable<String> {
    @Override public Iterator<String> iterator() {
        return ChainPresets.names().iterator();
    }
}
