package org.treps.io;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.treps.model.BadInputException;
import org.treps.model.ControlPoint;
import org.treps.model.RgbaImage;
import org.treps.model.Sizes;
import org.treps.model.SmoothStroke;
import org.treps.model.Stroke;

/**
 * Writes a stroke painting folder in format v1 (docs/stroke-format.md) as strokes arrive, so a
 * million-stroke painting never sits in memory. painting.xml goes to a temp file and is moved into
 * place by {@link #close()}; until then a previous painting.xml in the folder stays untouched.
 */
public final class StrokeFileWriter implements AutoCloseable {
    public static final String XML_NAME = "painting.xml";
    public static final String IMAGE_NAME = "painting.png";
    public static final int FORMAT_VERSION = 1;

    private final Path folder;
    private final Path temp;
    private final OutputStream out;
    private final XMLStreamWriter xml;
    private boolean failed;
    private boolean closed;

    private StrokeFileWriter(Path folder, int width, int height) throws IOException, XMLStreamException {
        this.folder = folder;
        Files.createDirectories(folder);
        this.temp = AtomicFiles.newTempFile(folder, XML_NAME);
        this.out = new BufferedOutputStream(Files.newOutputStream(temp), 1 << 16);
        this.xml = XMLOutputFactory.newFactory().createXMLStreamWriter(out, "UTF-8");
        xml.writeStartDocument("UTF-8", "1.0");
        xml.writeCharacters("\n");
        xml.writeStartElement("painting");
        xml.writeAttribute("version", Integer.toString(FORMAT_VERSION));
        xml.writeAttribute("width", Integer.toString(width));
        xml.writeAttribute("height", Integer.toString(height));
        xml.writeAttribute("image", IMAGE_NAME);
        xml.writeCharacters("\n");
    }

    /** Starts {@code folder/painting.xml} for a {@code width x height} canvas. */
    public static StrokeFileWriter create(Path folder, int width, int height) {
        String problem = Sizes.problem(width, height);
        if (problem != null) throw new BadInputException(folder, "cannot write a painting of " + problem);
        try {
            return new StrokeFileWriter(folder, width, height);
        } catch (IOException | XMLStreamException e) {
            throw new BadInputException(folder, "cannot write a stroke painting here (" + e.getMessage() + ")", e);
        }
    }

    /** Writes the finished colour image as painting.png. */
    public void colourImage(RgbaImage image) {
        ImageFiles.writePng(image, folder.resolve(IMAGE_NAME));
    }

    /** Writes atlas page {@code id} as strokes-ID.png and declares it in the stroke list. */
    public void atlasPage(int id, RgbaImage page) {
        String name = "strokes-" + id + ".png";
        ImageFiles.writePng(page, folder.resolve(name));
        run(() -> {
            xml.writeCharacters("  ");
            xml.writeEmptyElement("atlas");
            xml.writeAttribute("id", Integer.toString(id));
            xml.writeAttribute("file", name);
            xml.writeCharacters("\n");
        });
    }

    /** Appends a stroke; strokes are written in paint order, back to front. */
    public void stroke(Stroke s) {
        run(() -> {
            xml.writeCharacters("  ");
            boolean smooth = s instanceof SmoothStroke;
            if (smooth) xml.writeStartElement("stroke");
            else xml.writeEmptyElement("stroke");
            xml.writeAttribute("id", Integer.toString(s.id()));
            xml.writeAttribute("atlas", Integer.toString(s.atlasPage()));
            xml.writeAttribute("sx", Integer.toString(s.sourceX()));
            xml.writeAttribute("sy", Integer.toString(s.sourceY()));
            xml.writeAttribute("w", Integer.toString(s.width()));
            xml.writeAttribute("h", Integer.toString(s.height()));
            xml.writeAttribute("x", Integer.toString(s.x()));
            xml.writeAttribute("y", Integer.toString(s.y()));
            if (s.hasLayer()) xml.writeAttribute("layer", Integer.toString(s.layer()));
            if (s instanceof SmoothStroke ss) {
                xml.writeAttribute("colour", String.format("#%06X", ss.colourRgb()));
                xml.writeAttribute("size", Double.toString(ss.brushSize()));
                xml.writeCharacters("\n");
                for (ControlPoint p : ss.points()) {
                    xml.writeCharacters("    ");
                    xml.writeEmptyElement("point");
                    xml.writeAttribute("x", Double.toString(p.x()));
                    xml.writeAttribute("y", Double.toString(p.y()));
                    xml.writeAttribute("pressure", Double.toString(p.pressure()));
                    xml.writeCharacters("\n");
                }
                xml.writeCharacters("  ");
                xml.writeEndElement();
            }
            xml.writeCharacters("\n");
        });
    }

    /**
     * Gives up: removes the temp file and leaves any previous painting.xml as it was. Call it when
     * producing the strokes failed, before {@link #close()} (which then does nothing more).
     */
    public void abort() {
        failed = true;
        close();
    }

    /** Finishes painting.xml and moves it into place (unless a write failed, when the temp file is removed). */
    @Override public void close() {
        if (closed) return;
        closed = true;
        try {
            if (!failed) {
                xml.writeEndElement();
                xml.writeEndDocument();
                xml.writeCharacters("\n");
            }
            xml.close();
            out.close();
            if (failed) {
                Files.deleteIfExists(temp);
            } else {
                AtomicFiles.moveInPlace(temp, folder.resolve(XML_NAME));
            }
        } catch (IOException | XMLStreamException e) {
            throw new BadInputException(folder.resolve(XML_NAME), "cannot finish writing (" + e.getMessage() + ")", e);
        }
    }

    private interface XmlStep {
        void run() throws XMLStreamException;
    }

    private void run(XmlStep step) {
        if (closed) throw new IllegalStateException("writer already closed");
        try {
            step.run();
        } catch (XMLStreamException | RuntimeException e) {
            failed = true;
            throw new BadInputException(folder.resolve(XML_NAME), "cannot write (" + e.getMessage() + ")", e);
        }
    }
}
