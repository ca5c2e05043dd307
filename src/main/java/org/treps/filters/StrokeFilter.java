package org.treps.filters;

/** Runs on one stroke: turns its colour/working field into (a step towards) its height stamp. */
public interface StrokeFilter extends Filter {
    /** @param src the stroke's field; not modified. @return a new field of the same size */
    StrokeField apply(StrokeField src);
}
