package org.treps.io.maps;

import java.nio.file.Path;
import java.util.Locale;
import org.treps.model.BadInputException;

/** The image format of a map file, chosen by its extension. */
public enum MapFormat {
    PNG("png"), JPEG("jpeg"), GIF("gif");

    /** The ImageIO format name. */
    final String imageIoName;

    MapFormat(String imageIoName) {
        this.imageIoName = imageIoName;
    }

    public static MapFormat of(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".png")) return PNG;
        if (name.endsWith(".jpg") || name.endsWith(".jpeg")) return JPEG;
        if (name.endsWith(".gif")) return GIF;
        throw new BadInputException(file, "unknown map format; name the file .png, .jpg or .gif");
    }
}
