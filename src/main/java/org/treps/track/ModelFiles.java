package org.treps.track;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.HashMap;
import java.util.Map;

/**
 * Copies detector models from the classpath (/cascades/...) to temporary files, because OpenCV's
 * CascadeClassifier and TFLite reader only open real paths. Each model is extracted once per JVM.
 */
public final class ModelFiles {
    private static final Map<String, Path> EXTRACTED = new HashMap<>();

    private ModelFiles() {}

    /** The path of a real file holding classpath resource /cascades/{@code name}. */
    public static synchronized Path extract(String name) {
        Path done = EXTRACTED.get(name);
        if (done != null && Files.isRegularFile(done)) return done;
        String resource = "/cascades/" + name;
        try (InputStream in = ModelFiles.class.getResourceAsStream(resource)) {
            if (in == null) throw new IllegalStateException("detector model " + resource + " is missing from the classpath");
            String file = name.substring(name.lastIndexOf('/') + 1);
            int dot = file.lastIndexOf('.');
            Path tmp = Files.createTempFile("treps-" + file.substring(0, dot) + "-", file.substring(dot));
            tmp.toFile().deleteOnExit();
            Files.copy(in, tmp, StandardCopyOption.REPLACE_EXISTING);
            EXTRACTED.put(name, tmp);
            return tmp;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot extract detector model " + resource + " to a temporary file", e);
        }
    }
}
