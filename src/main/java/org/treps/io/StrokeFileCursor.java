package org.treps.io;

import java.util.NoSuchElementException;
import org.treps.io.StrokeXmlParser.Item;
import org.treps.io.StrokeXmlParser.StrokeRecord;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/** Strokes parsed one at a time from a painting.xml that {@link StrokeFileScan} has already checked. */
final class StrokeFileCursor implements StrokeCursor {
    private final StrokeXmlParser parser;
    private final AtlasPageCache pages;
    private Stroke next;
    private boolean done;

    StrokeFileCursor(StrokeFileScan.Result scan) {
        this.parser = new StrokeXmlParser(scan.file());
        this.pages = new AtlasPageCache(scan.pages());
    }

    @Override public boolean hasNext() {
        if (next == null && !done) {
            Item item = parser.next();
            while (item != null && !(item instanceof StrokeRecord)) item = parser.next();
            if (item == null) {
                done = true;
                parser.close();
            } else {
                next = ((StrokeRecord) item).toStroke(pages);
            }
        }
        return next != null;
    }

    @Override public Stroke next() {
        if (!hasNext()) throw new NoSuchElementException("no more strokes");
        Stroke s = next;
        next = null;
        // pages used only by earlier strokes can go now
        pages.reached(s.index());
        return s;
    }

    /** The pages behind this cursor's strokes (for tests of their release). */
    AtlasPageCache pages() { return pages; }

    @Override public void close() {
        done = true;
        next = null;
        parser.close();
        pages.close();
    }
}
