package org.treps.io.chain;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.treps.filters.FilterChain;
import org.treps.model.BadInputException;

/**
 * The four chains of the seed's performance table, shipped as XML resources in the chain file format:
 * Standard, Simple, Fast, Complex. They are parsed by {@link PresetXml} (the JDK's StAX, no Simple XML
 * at start-up) and checked by {@link ChainFiles} like any user file.
 */
public final class ChainPresets {
    private static final List<String> NAMES = List.of("standard", "simple", "fast", "complex");

    private ChainPresets() {}

    public static List<String> names() { return NAMES; }

    public static FilterChain load(String name) {
        String key = name.toLowerCase(Locale.ROOT);
        if (!NAMES.contains(key))
            throw new BadInputException("unknown chain preset '" + name + "'; presets are " + String.join(", ", NAMES));
        String resource = "presets/" + key + ".xml";
        try (InputStream in = ChainPresets.class.getResourceAsStream(resource)) {
            if (in == null) throw new IllegalStateException("preset resource " + resource + " is missing from the build");
            return ChainFiles.toChain(PresetXml.read(in.readAllBytes(), resource), Path.of(resource));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A preset name, or else a chain file path. */
    /** The chain file {@code nameOrPath} names (an input no output may replace), or null for a preset or none. */
    public static Path fileOf(String nameOrPath) {
        if (nameOrPath == null || NAMES.contains(nameOrPath.toLowerCase(Locale.ROOT))) return null;
        return Path.of(nameOrPath);
    }

    public static FilterChain presetOrFile(String nameOrPath) {
        if (NAMES.contains(nameOrPath.toLowerCase(Locale.ROOT))) return load(nameOrPath);
        Path file = Path.of(nameOrPath);
        if (!java.nio.file.Files.exists(file))
            throw new BadInputException(file, "no such chain file, and not a preset (" + String.join(", ", NAMES) + ")");
        return ChainFiles.read(file);
    }
}
