package org.treps.io;

import java.nio.file.Path;
import javax.xml.stream.XMLStreamReader;
import org.treps.model.BadInputException;

/**
 * Typed access to the attributes of the element a StAX reader stands on, with errors that name the
 * file, the line and what the element is ("stroke 17", "atlas 2"). Unknown attributes are simply
 * never asked for, which is how the format ignores them.
 */
final class XmlAttributes {
    private final XMLStreamReader xml;
    private final Path file;
    private String context;

    XmlAttributes(XMLStreamReader xml, Path file) {
        this.xml = xml;
        this.file = file;
    }

    /** Names the element in later messages, e.g. "stroke 17"; null for none. */
    XmlAttributes about(String what) {
        this.context = what;
        return this;
    }

    int line() {
        return xml.getLocation() == null ? -1 : xml.getLocation().getLineNumber();
    }

    String optional(String name) {
        return xml.getAttributeValue(null, name);
    }

    String required(String name) {
        String v = optional(name);
        if (v == null) throw error("<" + xml.getLocalName() + "> has no '" + name + "' attribute");
        return v;
    }

    /** An int attribute; refuses non-numbers and values outside the int range. */
    int requiredInt(String name) {
        return parseInt(name, required(name));
    }

    int optionalInt(String name, int fallback) {
        String v = optional(name);
        return v == null ? fallback : parseInt(name, v);
    }

    int requiredInt(String name, long min, long max) {
        int v = requiredInt(name);
        checkRange(name, v, min, max);
        return v;
    }

    void checkRange(String name, long v, long min, long max) {
        if (v < min || v > max)
            throw error("'" + name + "' is " + v + ", it must lie in " + min + ".." + max);
    }

    /** A finite double attribute. */
    double requiredDouble(String name) {
        String v = required(name).trim();
        double d;
        try {
            d = parseDecimal(v);
        } catch (NumberFormatException e) {
            throw error("'" + name + "' is '" + shorten(v) + "', not a number");
        }
        if (!Double.isFinite(d)) throw error("'" + name + "' is '" + shorten(v) + "', not a finite number");
        return d;
    }

    private static final double[] POWERS_OF_TEN = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
            1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /**
     * {@link Double#parseDouble}'s value, bit for bit, with a fast path for the short decimals a stroke file
     * holds ("648.5", "-0.79"): at most 15 digits make an integer below 2^53 and 10^k up to 22 is exact, so
     * one division, correctly rounded, gives the correctly rounded value. The 150,000 coordinates of a
     * 5,000-stroke painting took ~0.1 s of CPU in parseDouble at start-up. Anything else goes to parseDouble.
     */
    static double parseDecimal(String v) {
        int n = v.length(), i = 0;
        boolean negative = n > 0 && v.charAt(0) == '-';
        if (negative) i++;
        long mantissa = 0;
        int digits = 0, fraction = -1;
        for (; i < n; i++) {
            char c = v.charAt(i);
            if (c >= '0' && c <= '9') {
                mantissa = mantissa * 10 + (c - '0');
                digits++;
                if (fraction >= 0) fraction++;
            } else if (c == '.' && fraction < 0 && digits > 0) {
                fraction = 0;
            } else {
                return Double.parseDouble(v);
            }
        }
        if (digits == 0 || digits > 15 || fraction == 0) return Double.parseDouble(v);
        double d = fraction > 0 ? mantissa / POWERS_OF_TEN[fraction] : mantissa;
        return negative ? -d : d;
    }

    /** A colour written #RRGGBB, as 0xRRGGBB. */
    int requiredColour(String name) {
        String v = required(name).trim();
        boolean hex = v.length() == 7 && v.charAt(0) == '#'
                && v.substring(1).chars().allMatch(c -> Character.digit(c, 16) >= 0 && c < 128);
        if (!hex) throw error("'" + name + "' is '" + shorten(v) + "', not a colour written #RRGGBB");
        return Integer.parseInt(v.substring(1), 16);
    }

    private int parseInt(String name, String raw) {
        String v = raw.trim();
        long parsed;
        try {
            parsed = Long.parseLong(v);
        } catch (NumberFormatException e) {
            boolean digits = !v.isEmpty() && v.chars().allMatch(c -> Character.isDigit(c) || c == '-' || c == '+');
            throw error("'" + name + "' is '" + shorten(v) + "', " + (digits ? "outside the integer range" : "not an integer"));
        }
        if (parsed < Integer.MIN_VALUE || parsed > Integer.MAX_VALUE)
            throw error("'" + name + "' is " + v + ", outside the integer range");
        return (int) parsed;
    }

    BadInputException error(String problem) {
        return new BadInputException(file, line(), context == null ? problem : context + ": " + problem);
    }

    static String shorten(String v) {
        String s = v.length() > 40 ? v.substring(0, 40) + "..." : v;
        return s.replaceAll("\\p{Cntrl}", "?");
    }
}
