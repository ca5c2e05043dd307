package org.treps.filters;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Function;

/**
 * The declarative description of one kind of filter: its name, a one-line summary, its parameters in
 * order, and how to build a filter from parameter values and read them back. The GUI builds its
 * editors from it, the chain XML writes and reads through it, the CLI lists it.
 *
 * @param stroke whether the filter can run on strokes; {@code texture} whether on the whole height field
 */
public record FilterType<F extends Filter>(String name, String summary, Class<F> filterClass, List<Param> params,
                                           boolean stroke, boolean texture,
                                           Function<List<Object>, F> factory, Function<F, List<Object>> values) {
    public FilterType {
        Objects.requireNonNull(name, "name");
        params = List.copyOf(params);
    }

    /** The filter with every parameter at its default. */
    public F defaults() {
        return create(Map.of());
    }

    /** Builds a filter; missing parameters take their defaults. Throws IllegalArgumentException on a bad value or unknown name. */
    public F create(Map<String, Object> byName) {
        for (String key : byName.keySet())
            if (param(key) == null) throw new IllegalArgumentException(name + " has no parameter '" + key + "'; it has " + paramNames());
        List<Object> args = new ArrayList<>();
        for (Param p : params) args.add(p.validate(byName.getOrDefault(p.name(), p.defaultValue())));
        return factory.apply(args);
    }

    /** The filter's parameter values by name, in declaration order. */
    public Map<String, Object> valuesOf(Filter filter) {
        List<Object> v = values.apply(filterClass.cast(filter));
        Map<String, Object> out = new LinkedHashMap<>();
        for (int i = 0; i < params.size(); i++) out.put(params.get(i).name(), v.get(i));
        return out;
    }

    public Param param(String paramName) {
        for (Param p : params) if (p.name().equals(paramName)) return p;
        return null;
    }

    private String paramNames() {
        List<String> names = new ArrayList<>();
        for (Param p : params) names.add(p.name());
        return names.isEmpty() ? "none" : String.join(", ", names);
    }
}
