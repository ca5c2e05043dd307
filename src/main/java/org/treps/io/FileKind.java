package org.treps.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * What a file handed to TRePS is (dropped on the window, named on a desktop's "Open with"), judged without reading
 * more than an XML file's first element: a painting (stroke folder, its painting.xml, an image), a filter chain, or a
 * light-position capture. The reader that opens it still checks it whole.
 */
public enum FileKind {
    /** A stroke-painting folder, a painting.xml (root element &lt;painting&gt;) or a PNG/JPEG/GIF/BMP image. */
    PAINTING,
    /** A filter-chain file (root element &lt;chain&gt;). */
    CHAIN,
    /** An LP capture file (.lp): light directions of a photo series. */
    CAPTURE,
    /** Anything else. */
    UNKNOWN;

    private static final Set<String> IMAGES = Set.of("png", "jpg", "jpeg", "gif", "bmp");

    /** The kind of {@code file}; UNKNOWN for a missing file or one that is none of the others. */
    public static FileKind of(Path file) {
        if (Files.isDirectory(file)) return PAINTING;   // the stroke reader says when the folder is not one
        if (!Files.isRegularFile(file)) return UNKNOWN;
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        String ext = name.contains(".") ? name.substring(name.lastIndexOf('.') + 1) : "";
        if (IMAGES.contains(ext)) return PAINTING;
        if (ext.equals("lp")) return CAPTURE;
        if (ext.equals("xml")) {
            String root = rootElement(file);
            if ("painting".equals(root)) return PAINTING;
            if ("chain".equals(root)) return CHAIN;
        }
        return UNKNOWN;
    }

    /** The local name of the document's first element, or null when it is not well-formed up to there. */
    static String rootElement(Path file) {
        XMLInputFactory f = XMLInputFactory.newFactory();
        // no DTDs, no external entities: a dropped file is untrusted
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        try (InputStream in = Files.newInputStream(file)) {
            XMLStreamReader r = f.createXMLStreamReader(in);
            try {
                while (r.hasNext()) if (r.next() == XMLStreamConstants.START_ELEMENT) return r.getLocalName();
                return null;
            } finally {
                r.close();
            }
        } catch (IOException | XMLStreamException e) {
            return null;
        }
    }
}
