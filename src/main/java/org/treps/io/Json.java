package org.treps.io;

import com.google.gson.Strictness;
import com.google.gson.stream.JsonReader;
import com.google.gson.stream.JsonToken;
import com.google.gson.stream.JsonWriter;
import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The one way TRePS reads and writes JSON (view states, the kiosk's status, Relight's info.json, a GLB's JSON chunk):
 * plain trees of {@link Map} (keys in insertion order), {@link List}, String, Number, Boolean and null, through Gson's
 * streaming reader and writer, so escapes (quotes, control characters, \\u escapes) are the library's, not ours.
 */
public final class Json {
    private Json() {}

    /** An object of {@code namesAndValues} (name, value, name, value, ...), its names in that order. */
    public static Map<String, Object> object(Object... namesAndValues) {
        if (namesAndValues.length % 2 != 0) throw new IllegalArgumentException("names and values come in pairs");
        Map<String, Object> m = new LinkedHashMap<>();
        for (int i = 0; i < namesAndValues.length; i += 2) {
            if (!(namesAndValues[i] instanceof String name)) throw new IllegalArgumentException("a name must be a string, was " + namesAndValues[i]);
            if (m.put(name, namesAndValues[i + 1]) != null || m.size() != i / 2 + 1) throw new IllegalArgumentException("\"" + name + "\" is given twice");
        }
        return m;
    }

    /**
     * The tree as JSON text, objects and arrays indented by two spaces, ending in a newline. Doubles are written as
     * {@link Double#toString} writes them (every bit survives a round trip); a float is written as the double of the
     * same value, so a reader that parses doubles gets the float's exact value back.
     *
     * @throws IllegalArgumentException on a value of another type, a non-string key, NaN or an infinity
     */
    public static String write(Object tree) {
        return write(tree, "  ") + "\n";
    }

    /** The tree as JSON text on one line, with no spaces (a GLB's JSON chunk). */
    public static String writeCompact(Object tree) {
        return write(tree, "");
    }

    private static String write(Object tree, String indent) {
        StringWriter text = new StringWriter();
        try (JsonWriter w = new JsonWriter(text)) {
            w.setIndent(indent);
            w.setStrictness(Strictness.STRICT);
            w.setHtmlSafe(false);   // '<' and '&' stay as they are; no browser parses these files as HTML
            w.setSerializeNulls(true);
            value(w, tree);
        } catch (IOException e) {
            throw new UncheckedIOException(e);   // a StringWriter does not fail
        }
        return text.toString();
    }

    private static void value(JsonWriter w, Object v) throws IOException {
        if (v == null) {
            w.nullValue();
        } else if (v instanceof String s) {
            w.value(s);
        } else if (v instanceof Boolean b) {
            w.value(b.booleanValue());
        } else if (v instanceof Double || v instanceof Float) {
            w.value(((Number) v).doubleValue());
        } else if (v instanceof Long || v instanceof Integer || v instanceof Short || v instanceof Byte) {
            w.value(((Number) v).longValue());
        } else if (v instanceof Map<?, ?> m) {
            w.beginObject();
            for (Map.Entry<?, ?> e : m.entrySet()) {
                if (!(e.getKey() instanceof String key)) throw new IllegalArgumentException("a JSON object's key must be a string, was " + e.getKey());
                w.name(key);
                value(w, e.getValue());
            }
            w.endObject();
        } else if (v instanceof Collection<?> c) {
            w.beginArray();
            for (Object o : c) value(w, o);
            w.endArray();
        } else if (v instanceof double[] a) {
            w.beginArray();
            for (double d : a) w.value(d);
            w.endArray();
        } else if (v instanceof float[] a) {
            w.beginArray();
            for (float f : a) w.value((double) f);
            w.endArray();
        } else {
            throw new IllegalArgumentException("no JSON for a " + v.getClass().getName());
        }
    }

    /**
     * The tree of one JSON value (strict RFC 8259): objects as LinkedHashMaps, arrays as Lists, numbers as Doubles.
     *
     * @throws IllegalArgumentException naming the line, column and path of what it cannot read, or a name given twice
     */
    public static Object read(String text) {
        try (JsonReader r = new JsonReader(new StringReader(text))) {
            r.setStrictness(Strictness.STRICT);
            Object v = read(r);
            if (r.peek() != JsonToken.END_DOCUMENT) throw new IllegalArgumentException("more text after the value " + r);
            return v;
        } catch (IOException | IllegalStateException | NumberFormatException e) {
            // MalformedJsonException and EOFException are IOExceptions; a wrong token is an IllegalStateException
            throw new IllegalArgumentException(e.getMessage(), e);
        }
    }

    private static Object read(JsonReader r) throws IOException {
        switch (r.peek()) {
            case BEGIN_OBJECT -> {
                Map<String, Object> m = new LinkedHashMap<>();
                r.beginObject();
                while (r.hasNext()) {
                    String name = r.nextName();
                    if (m.containsKey(name)) throw new IllegalArgumentException("\"" + name + "\" is given twice " + r);
                    m.put(name, read(r));
                }
                r.endObject();
                return m;
            }
            case BEGIN_ARRAY -> {
                List<Object> l = new ArrayList<>();
                r.beginArray();
                while (r.hasNext()) l.add(read(r));
                r.endArray();
                return l;
            }
            case STRING -> { return r.nextString(); }
            case NUMBER -> { return r.nextDouble(); }
            case BOOLEAN -> { return r.nextBoolean(); }
            case NULL -> {
                r.nextNull();
                return null;
            }
            default -> throw new IllegalArgumentException("no value here " + r);
        }
    }
}
