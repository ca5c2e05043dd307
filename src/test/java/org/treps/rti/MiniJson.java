package org.treps.rti;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** Enough of a JSON parser for info.json and view-state files: objects, arrays, strings, numbers, literals. */
final class MiniJson {
    private final String s;
    private int at;

    private MiniJson(String s) { this.s = s; }

    static Object parse(String text) {
        MiniJson p = new MiniJson(text);
        Object v = p.value();
        p.space();
        if (p.at != text.length()) throw new IllegalArgumentException("trailing text at " + p.at);
        return v;
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> object(Object o) { return (Map<String, Object>) o; }

    static double[] numbers(Object o) {
        List<?> l = (List<?>) o;
        double[] v = new double[l.size()];
        for (int i = 0; i < v.length; i++) v[i] = ((Number) l.get(i)).doubleValue();
        return v;
    }

    private Object value() {
        space();
        char c = s.charAt(at);
        if (c == '{') {
            at++;
            Map<String, Object> m = new LinkedHashMap<>();
            space();
            if (s.charAt(at) == '}') { at++; return m; }
            while (true) {
                space();
                String key = (String) value();
                space();
                if (s.charAt(at++) != ':') throw new IllegalArgumentException("expected : at " + (at - 1));
                m.put(key, value());
                space();
                char d = s.charAt(at++);
                if (d == '}') return m;
                if (d != ',') throw new IllegalArgumentException("expected , or } at " + (at - 1));
            }
        }
        if (c == '[') {
            at++;
            List<Object> l = new ArrayList<>();
            space();
            if (s.charAt(at) == ']') { at++; return l; }
            while (true) {
                l.add(value());
                space();
                char d = s.charAt(at++);
                if (d == ']') return l;
                if (d != ',') throw new IllegalArgumentException("expected , or ] at " + (at - 1));
            }
        }
        if (c == '"') {
            StringBuilder b = new StringBuilder();
            at++;
            while (s.charAt(at) != '"') {
                char d = s.charAt(at++);
                if (d == '\\') {
                    char e = s.charAt(at++);
                    b.append(switch (e) { case 'n' -> '\n'; case 't' -> '\t'; case 'u' -> { at += 4; yield (char) Integer.parseInt(s.substring(at - 4, at), 16); } default -> e; });
                } else b.append(d);
            }
            at++;
            return b.toString();
        }
        if (s.startsWith("true", at)) { at += 4; return Boolean.TRUE; }
        if (s.startsWith("false", at)) { at += 5; return Boolean.FALSE; }
        if (s.startsWith("null", at)) { at += 4; return null; }
        int start = at;
        while (at < s.length() && "+-0123456789.eE".indexOf(s.charAt(at)) >= 0) at++;
        if (start == at) throw new IllegalArgumentException("unexpected '" + c + "' at " + at);
        return Double.parseDouble(s.substring(start, at));
    }

    private void space() { while (at < s.length() && Character.isWhitespace(s.charAt(at))) at++; }
}
