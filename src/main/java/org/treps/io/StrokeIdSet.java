package org.treps.io;

import java.util.Arrays;

/**
 * Finds duplicate stroke ids among millions without boxing: ids are packed with their line number
 * into one long each (8 bytes a stroke, 8 MB for a million), sorted once at the end.
 * Small ids, the common case, are also caught at once in a bit set so the error comes early.
 */
final class StrokeIdSet {
    /** Ids below this are tracked in a bit set as they arrive (at most 2 MB). */
    private static final int EAGER_LIMIT = 1 << 24;

    private final java.util.BitSet seen = new java.util.BitSet();
    private long[] packed = new long[1024];
    private int size;

    /** Records {@code id} first read on {@code line}; returns false when a small id was seen before. */
    boolean add(int id, int line) {
        if (id < EAGER_LIMIT) {
            if (seen.get(id)) return false;
            seen.set(id);
            return true;
        }
        if (size == packed.length) packed = Arrays.copyOf(packed, Math.max(1024, packed.length + (packed.length >> 1)));
        packed[size++] = ((long) id << 32) | (line & 0xFFFFFFFFL);
        return true;
    }

    /** For the large ids: a duplicate as {id, line of the later occurrence}, or null when all differ. */
    int[] firstDuplicate() {
        Arrays.sort(packed, 0, size);
        int[] best = null;
        for (int i = 1; i < size; i++) {
            int id = (int) (packed[i] >>> 32);
            if (id == (int) (packed[i - 1] >>> 32)) {
                int line = (int) packed[i];
                if (best == null || line < best[1]) best = new int[] {id, line};
            }
        }
        return best;
    }
}
