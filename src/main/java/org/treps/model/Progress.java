package org.treps.model;

/** Receives progress of long work (strokes composed, frames rendered). Called from worker threads. */
@FunctionalInterface
public interface Progress {
    /** {@code total} may be -1 when unknown. */
    void update(long done, long total);

    Progress NONE = (done, total) -> {};
}
