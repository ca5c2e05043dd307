package org.treps.io;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.treps.model.BadInputException;
import org.treps.model.ControlPoint;
import org.treps.model.Progress;
import org.treps.model.SimpleStroke;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;
import org.treps.model.Stroke.Placement;
import org.treps.model.StrokeImageSource;

/**
 * Walks a painting.xml with StAX one top-level element at a time, checking each element on its own
 * (attributes present, numbers in range). Checks that need the whole file (duplicate ids, atlas
 * rectangles against their pages) belong to {@link StrokeFileScan}. Never holds more than one stroke.
 */
final class StrokeXmlParser implements AutoCloseable {
    /** Highest layer number; layers are few in practice and a bounded range keeps their set small. */
    static final int MAX_LAYER = 65535;
    /** Most control points one stroke may carry (a stroke's points are held while it is read). */
    static final int MAX_POINTS = 100_000;

    record Header(int version, int width, int height, String image, int line) {}

    sealed interface Item permits AtlasDeclaration, StrokeRecord {}

    record AtlasDeclaration(int id, String file, int line) implements Item {}

    /** One stroke as read; {@code points} is empty for a simple stroke. */
    record StrokeRecord(Placement placement, int line, int colourRgb, double brushSize, List<ControlPoint> points) implements Item {
        boolean smooth() { return !points.isEmpty(); }

        Stroke toStroke(StrokeImageSource images) {
            return smooth() ? new SmoothStroke(placement, images, colourRgb, brushSize, points) : new SimpleStroke(placement, images);
        }
    }

    private final Path file;
    private final InputStream in;
    private final XMLStreamReader xml;
    private final XmlAttributes attrs;
    private final Header header;
    private int nextIndex;
    private boolean ended;

    StrokeXmlParser(Path file) {
        this(file, Progress.NONE);
    }

    /** Reads {@code file}, reporting bytes read to {@code progress}. */
    StrokeXmlParser(Path file, Progress progress) {
        this.file = file;
        try {
            InputStream raw = Files.newInputStream(file);
            if (progress != Progress.NONE) raw = new ProgressInputStream(raw, Math.max(1, Files.size(file)), progress);
            this.in = new BufferedInputStream(raw, 1 << 16);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file, "file not found", e);
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read (" + e.getMessage() + ")", e);
        }
        try {
            this.xml = SafeXml.reader(in);
        } catch (XMLStreamException e) {
            closeQuietly();
            throw malformed(e);
        }
        this.attrs = new XmlAttributes(xml, file);
        try {
            this.header = readRoot();
        } catch (RuntimeException e) {
            close();
            throw e;
        }
    }

    Header header() { return header; }

    /** The next atlas or stroke element, or null after {@code </painting>}. */
    Item next() {
        while (!ended) {
            int event = advance();
            if (event == XMLStreamConstants.END_ELEMENT) {
                ended = true;
                expectEndOfDocument();
                return null;
            }
            if (event != XMLStreamConstants.START_ELEMENT) continue;
            String name = xml.getLocalName();
            if (name.equals("atlas")) return readAtlas();
            if (name.equals("stroke")) return readStroke();
            skipElement(); // a later minor version may add elements; v1 readers pass over them
        }
        return null;
    }

    private Header readRoot() {
        int event;
        do {
            event = advance();
        } while (event != XMLStreamConstants.START_ELEMENT);
        attrs.about(null);
        if (!xml.getLocalName().equals("painting"))
            throw attrs.error("the root element is <" + xml.getLocalName() + ">, expected <painting>");
        String version = attrs.optional("version");
        if (version == null) throw attrs.error("<painting> has no 'version' attribute (this reader handles version=\"1\")");
        if (!version.trim().equals("1"))
            throw attrs.error("stroke-file version '" + XmlAttributes.shorten(version) + "' is not supported (this reader handles version 1)");
        int width = attrs.requiredInt("width");
        int height = attrs.requiredInt("height");
        String image = attrs.required("image");
        return new Header(1, width, height, image, attrs.line());
    }

    private AtlasDeclaration readAtlas() {
        attrs.about("atlas");
        int id = attrs.requiredInt("id", 0, Integer.MAX_VALUE);
        attrs.about("atlas " + id);
        String name = attrs.required("file");
        int line = attrs.line();
        skipElement();
        return new AtlasDeclaration(id, name, line);
    }

    private StrokeRecord readStroke() {
        attrs.about("stroke");
        int id = attrs.requiredInt("id", 0, Integer.MAX_VALUE);
        attrs.about("stroke " + id);
        int line = attrs.line();
        int atlas = attrs.requiredInt("atlas", 0, Integer.MAX_VALUE);
        int sx = attrs.requiredInt("sx", 0, Integer.MAX_VALUE);
        int sy = attrs.requiredInt("sy", 0, Integer.MAX_VALUE);
        int w = attrs.requiredInt("w");
        int h = attrs.requiredInt("h");
        if (w <= 0 || h <= 0) throw attrs.error("size " + w + "x" + h + " is not positive");
        int x = attrs.requiredInt("x");
        int y = attrs.requiredInt("y");
        int layer = Stroke.NO_LAYER;
        if (attrs.optional("layer") != null) {
            layer = attrs.requiredInt("layer");
            attrs.checkRange("layer", layer, 0, MAX_LAYER);
        }
        boolean hasColour = attrs.optional("colour") != null;
        int colour = hasColour ? attrs.requiredColour("colour") : 0;
        boolean hasSize = attrs.optional("size") != null;
        double size = hasSize ? attrs.requiredDouble("size") : 0;
        if (hasSize && size < 0) throw attrs.error("brush 'size' is " + size + ", it must not be negative");
        Placement placement = new Placement(id, nextIndex, x, y, w, h, atlas, sx, sy, layer);

        List<ControlPoint> points = readPoints();
        if (!points.isEmpty() && !(hasColour && hasSize)) {
            throw new BadInputException(file, line, "stroke " + id + ": a stroke with <point>s needs 'colour' and 'size' attributes");
        }
        nextIndex++;
        return new StrokeRecord(placement, line, colour, size, points);
    }

    /** Reads the children of the current stroke up to its end tag. */
    private List<ControlPoint> readPoints() {
        List<ControlPoint> points = new ArrayList<>();
        String context = "stroke " + xml.getAttributeValue(null, "id");
        while (true) {
            int event = advance();
            if (event == XMLStreamConstants.END_ELEMENT) return points;
            if (event != XMLStreamConstants.START_ELEMENT) continue;
            if (!xml.getLocalName().equals("point")) {
                skipElement();
                continue;
            }
            attrs.about(context + ", point " + (points.size() + 1));
            if (points.size() == MAX_POINTS) throw attrs.error("more than " + MAX_POINTS + " points in one stroke");
            double px = attrs.requiredDouble("x");
            double py = attrs.requiredDouble("y");
            double pressure = attrs.requiredDouble("pressure");
            if (pressure < 0 || pressure > 1) throw attrs.error("'pressure' is " + pressure + ", it must lie in 0..1");
            points.add(new ControlPoint(px, py, pressure));
            skipElement();
        }
    }

    /** Skips from the current start tag to its matching end tag. */
    private void skipElement() {
        int depth = 1;
        while (depth > 0) {
            int event = advance();
            if (event == XMLStreamConstants.START_ELEMENT) depth++;
            else if (event == XMLStreamConstants.END_ELEMENT) depth--;
        }
    }

    private void expectEndOfDocument() {
        while (true) {
            try {
                if (!xml.hasNext()) return;
            } catch (XMLStreamException e) {
                throw malformed(e);
            }
            if (advance() == XMLStreamConstants.END_DOCUMENT) return;
        }
    }

    /** The next event; a DOCTYPE or entity reference is an error, never skipped. */
    private int advance() {
        int event;
        try {
            if (!xml.hasNext()) throw new BadInputException(file, lineNow(), "malformed XML: the file ends before </painting>");
            event = xml.next();
        } catch (XMLStreamException e) {
            throw malformed(e);
        } catch (IllegalStateException | java.util.NoSuchElementException e) {
            throw new BadInputException(file, lineNow(), "malformed XML: the file ends before </painting>", e);
        }
        if (event == XMLStreamConstants.DTD)
            throw new BadInputException(file, lineNow(), "a DOCTYPE is not allowed in a stroke file (DTDs and entities are refused for safety)");
        if (event == XMLStreamConstants.ENTITY_REFERENCE || event == XMLStreamConstants.ENTITY_DECLARATION)
            throw new BadInputException(file, lineNow(), "entity references are not allowed in a stroke file");
        if (event == XMLStreamConstants.END_DOCUMENT && !ended)
            throw new BadInputException(file, lineNow(), "malformed XML: the file ends before </painting>");
        return event;
    }

    private int lineNow() {
        return xml.getLocation() == null ? -1 : xml.getLocation().getLineNumber();
    }

    private BadInputException malformed(XMLStreamException e) {
        return new BadInputException(file, SafeXml.line(e), "malformed XML: " + SafeXml.describe(e), e);
    }

    @Override public void close() {
        try {
            if (xml != null) xml.close();
        } catch (XMLStreamException ignored) {
            // the stream below is closed next either way
        }
        closeQuietly();
    }

    private void closeQuietly() {
        try {
            in.close();
        } catch (IOException ignored) {
            // reading is finished; nothing to lose
        }
    }
}
