package org.treps.rti;

import java.util.List;
import java.util.Map;
import org.treps.io.Json;

/** info.json read as a tree by the project's JSON reader (the library's parser), and the casts the tests need. */
final class JsonTrees {
    private JsonTrees() {}

    static Object parse(String text) { return Json.read(text); }

    @SuppressWarnings("unchecked")
    static Map<String, Object> object(Object o) { return (Map<String, Object>) o; }

    static double[] numbers(Object o) {
        List<?> l = (List<?>) o;
        double[] v = new double[l.size()];
        for (int i = 0; i < v.length; i++) v[i] = ((Number) l.get(i)).doubleValue();
        return v;
    }
}
