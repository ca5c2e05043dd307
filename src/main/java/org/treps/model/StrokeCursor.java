package org.treps.model;

import java.util.Iterator;

/** Strokes in paint order, read as they are asked for. Close it to release the file and atlas pages. */
public interface StrokeCursor extends Iterator<Stroke>, AutoCloseable {
    @Override void close();
}
