package org.treps.io.maps;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Locale;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.treps.model.YAxis;
import org.w3c.dom.Node;

/** A normal map's Y convention as its PNG records it: the tEXt entry {@value NormalMapFiles#Y_KEYWORD} and a comment. */
final class NormalMapConvention {
    private NormalMapConvention() {}

    /** The tEXt entries that record the convention (read back by {@link #recorded}). */
    static java.util.Map<String, String> text(YAxis y) {
        java.util.Map<String, String> text = new java.util.LinkedHashMap<>();
        text.put(NormalMapFiles.Y_KEYWORD, y.name().toLowerCase(Locale.ROOT));
        text.put("Comment", y == YAxis.UP
                ? "TRePS normal map: +Y up (OpenGL), RGB = (n + 1) / 2"
                : "TRePS normal map: +Y down (DirectX), RGB = (n + 1) / 2");
        return text;
    }

    /** The convention recorded in a PNG's tEXt entry, or null when the file records none. */
    static YAxis recorded(Path file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(Files.newInputStream(file))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) return null;
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, false);
                IIOMetadata meta = reader.getImageMetadata(0);
                if (meta == null || !java.util.Arrays.asList(meta.getMetadataFormatNames()).contains("javax_imageio_png_1.0")) return null;
                return find(meta.getAsTree("javax_imageio_png_1.0"));
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    private static YAxis find(Node node) {
        if ("tEXtEntry".equals(node.getNodeName()) && node instanceof IIOMetadataNode e
                && NormalMapFiles.Y_KEYWORD.equals(e.getAttribute("keyword"))) {
            String v = e.getAttribute("value").trim().toLowerCase(Locale.ROOT);
            if (v.startsWith("up")) return YAxis.UP;
            if (v.startsWith("down")) return YAxis.DOWN;
        }
        for (Node c = node.getFirstChild(); c != null; c = c.getNextSibling()) {
            YAxis y = find(c);
            if (y != null) return y;
        }
        return null;
    }
}
