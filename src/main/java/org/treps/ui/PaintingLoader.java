package org.treps.ui;

import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;

/** Reads what the designer opened: an image file, or (once the stroke reader lands) a stroke painting. */
final class PaintingLoader {
    private PaintingLoader() {}

    static Painting open(Path file) {
        if (Files.isDirectory(file) || file.getFileName().toString().toLowerCase().endsWith(".xml"))
            throw new BadInputException(file, "stroke paintings cannot be opened by this build yet; open an image instead");
        String name = file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return Painting.ofImage(dot > 0 ? name.substring(0, dot) : name, file, ImageFiles.read(file));
    }
}
