package org.treps.render.viewer;

import com.jogamp.common.util.cache.TempJarCache;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * JOGL unpacks its native libraries into a folder of its own under java.io.tmpdir
 * ({@code jogamp_0000/file_cache/jlnNNN/...}) and leaves it behind at exit, for the next JOGL process to delete.
 * A kiosk restarted by systemd many times a week must leave the temp folder as it found it, so it asks for its
 * own copy to go when the JVM ends (after every window is closed; Linux lets a loaded library be unlinked).
 */
public final class GlTempFiles {
    private GlTempFiles() {}

    /** Deletes this process's unpacked JOGL libraries at JVM exit; does nothing when JOGL has not unpacked any. */
    public static void deleteOnExit() {
        Runtime.getRuntime().addShutdownHook(new Thread(GlTempFiles::delete, "treps-gl-temp-files"));
    }

    private static void delete() {
        if (!TempJarCache.isInitialized(false)) return;
        File individual = TempJarCache.getTempFileCache().getTempDir();
        if (individual == null || individual.getParentFile() == null) return;
        Path instance = individual.getParentFile().toPath();
        try {
            deleteTree(instance);
            Files.deleteIfExists(instance.resolveSibling(instance.getFileName() + ".lck"));
            Files.deleteIfExists(instance.resolveSibling(instance.getFileName() + ".tmp"));
            // file_cache and jogamp_0000 go too, but only when no other JOGL process is using them
            for (Path p = instance.getParent(); p != null && p.getFileName().toString().matches("file_cache|jogamp_\\d+"); p = p.getParent()) {
                try (Stream<Path> left = Files.list(p)) {
                    if (left.findAny().isPresent()) break;
                }
                Files.deleteIfExists(p);
            }
        } catch (IOException e) {
            // the JVM is exiting; JOGL's next start clears what is left
        }
    }

    private static void deleteTree(Path root) throws IOException {
        if (!Files.exists(root)) return;
        try (Stream<Path> all = Files.walk(root)) {
            for (Path p : all.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
        }
    }
}
