package org.treps.ui;

import java.nio.file.Path;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;

/** Reads what the designer opened: a stroke painting (folder or painting.xml) or an image. */
final class PaintingLoader {
    private PaintingLoader() {}

    static Painting open(Path file) {
        return PaintingFiles.open(file);
    }
}
