package org.treps.render.viewer;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The little JSON a view-state file needs: objects, arrays, strings without escapes beyond \" and \\, numbers,
 * true/false/null. Throws {@link IllegalArgumentException} naming the offset of the first thing it cannot read.
 */
final class JsonText {
    private final String s;
    private int at;

    private JsonText(String s) { this.s = s; }

    static Object parse(String text) {
        JsonText p = new JsonText(text);
        Object v = p.value();
        p.space();
        if (p.at != text.length()) throw new IllegalArgumentException("unexpected text at character " + p.at);
        return v;
    }

    private Object value() {
        space();
        if (at >= s.length()) throw new IllegalArgumentException("the text ends where a value should be");
        char c = s.charAt(at);
        if (c == '{') return object();
        if (c == '[') return array();
        if (c == '"') return string();
        for (String word : new String[] {"true", "false", "null"})
            if (s.startsWith(word, at)) {
                at += word.length();
                return word.equals("null") ? null : Boolean.valueOf(word);
            }
        int start = at;
        while (at < s.length() && "+-0123456789.eE".indexOf(s.charAt(at)) >= 0) at++;
        try {
            return Double.parseDouble(s.substring(start, at));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("not a value at character " + start);
        }
    }

    private Map<String, Object> object() {
        Map<String, Object> m = new LinkedHashMap<>();
        at++;
        space();
        if (peek() == '}') { at++; return m; }
        while (true) {
            space();
            if (peek() != '"') throw new IllegalArgumentException("expected a name at character " + at);
            String key = string();
            space();
            expect(':');
            m.put(key, value());
            space();
            if (peek() == '}') { at++; return m; }
            expect(',');
        }
    }

    private List<Object> array() {
        List<Object> l = new ArrayList<>();
        at++;
        space();
        if (peek() == ']') { at++; return l; }
        while (true) {
            l.add(value());
            space();
            if (peek() == ']') { at++; return l; }
            expect(',');
        }
    }

    private String string() {
        StringBuilder b = new StringBuilder();
        at++;
        while (peek() != '"') {
            char c = s.charAt(at++);
            if (c == '\\') c = s.charAt(at++);
            b.append(c);
        }
        at++;
        return b.toString();
    }

    private char peek() {
        if (at >= s.length()) throw new IllegalArgumentException("the text ends early");
        return s.charAt(at);
    }

    private void expect(char c) {
        if (peek() != c) throw new IllegalArgumentException("expected '" + c + "' at character " + at);
        at++;
    }

    private void space() { while (at < s.length() && Character.isWhitespace(s.charAt(at))) at++; }

    static String quote(String v) { return '"' + v.replace("\\", "\\\\").replace("\"", "\\\"") + '"'; }
}
