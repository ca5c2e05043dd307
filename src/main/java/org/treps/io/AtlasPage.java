package org.treps.io;

import java.nio.file.Path;

/**
 * An atlas page as the pre-scan found it: its file, its size from the PNG header, and the paint-order
 * index of the last stroke cut from it (-1 when no stroke uses it), after which it may be released.
 */
record AtlasPage(int id, Path file, int width, int height, int lastUse) {
    boolean contains(long sx, long sy, long w, long h) {
        return sx >= 0 && sy >= 0 && sx + w <= width && sy + h <= height;
    }
}
