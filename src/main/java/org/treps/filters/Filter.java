package org.treps.filters;

/**
 * A surface-modelling filter: an immutable value with validated parameters. Its {@link FilterType}
 * describes the parameters once for the GUI, the chain XML and the CLI.
 */
public interface Filter {
    /** The registry name, as written in chain files (e.g. "Blur"). */
    default String name() { return type().name(); }

    /** The declarative description of this filter's kind and parameters. */
    FilterType<?> type();
}
