package org.treps.io;

import java.util.Iterator;
import java.util.NoSuchElementException;
import org.treps.io.StrokeXmlParser.Item;
import org.treps.io.StrokeXmlParser.StrokeRecord;
import org.treps.model.Stroke;
import org.treps.model.StrokeCursor;

/**
 * Strokes of a painting.xml that {@link StrokeFileScan} has already checked: the records the scan kept,
 * or else parsed again one at a time.
 */
final class StrokeFileCursor implements StrokeCursor {
    /** Null when the scan kept the strokes. */
    private final StrokeXmlParser parser;
    /** The scan's records, or null when they are parsed again. */
    private final Iterator<StrokeRecord> kept;
    private final AtlasPageCache pages;
    private Stroke next;
    private boolean done;

    StrokeFileCursor(StrokeFileScan.Result scan) {
        this.kept = scan.strokes() == null ? null : scan.strokes().iterator();
        this.parser = kept == null ? new StrokeXmlParser(scan.file()) : null;
        this.pages = new AtlasPageCache(scan.pages(), scan.early().take());
    }

    @Override public boolean hasNext() {
        if (next == null && !done && kept != null) {
            if (kept.hasNext()) next = kept.next().toStroke(pages);
            else done = true;
        } else if (next == null && !done) {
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
        if (parser != null) parser.close();
        pages.close();
    }
}
