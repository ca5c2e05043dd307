package org.treps.io;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The application's own files that are folders on disk, not class-path resources (the sample paintings, the docs):
 * looked up first beside the jar this class was loaded from (an installed TRePS: /opt/treps/lib/app/samples), then in
 * the folder the source-tree launcher names as {@code treps.home}, then in the working folder (a test run). An
 * installed TRePS therefore never reads a source tree, wherever it is started from.
 */
public final class AppFolder {
    private AppFolder() {}

    /** The folder holding the running treps.jar, or null when the classes are not in a jar (the test run). */
    public static Path jarFolder() {
        try {
            var source = AppFolder.class.getProtectionDomain().getCodeSource();
            if (source == null) return null;
            Path code = Path.of(source.getLocation().toURI());
            return Files.isRegularFile(code) ? code.getParent() : null;
        } catch (URISyntaxException | RuntimeException e) {
            return null;   // an unusual class loader: no jar folder to look in
        }
    }

    /** Where {@code relative} (e.g. "samples/astronaut-strokes") is looked for, in order. */
    public static List<Path> candidates(String relative) {
        List<Path> out = new ArrayList<>();
        Path jar = jarFolder();
        if (jar != null) out.add(jar.resolve(relative));
        String home = System.getProperty("treps.home");
        if (home != null && !home.isBlank()) out.add(Path.of(home).resolve(relative));
        out.add(Path.of(relative));
        return out;
    }

    /** The first candidate that exists, absolute; null when none does. */
    public static Path find(String relative) {
        for (Path p : candidates(relative)) if (Files.exists(p)) return p.toAbsolutePath();
        return null;
    }
}
