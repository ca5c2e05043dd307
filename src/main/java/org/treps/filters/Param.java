package org.treps.filters;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * One filter parameter, described once for the GUI (spinner, combo box, check box), the chain XML
 * and the CLI: name, kind, range or choices, default and unit. Values are Integer, Double, Boolean
 * or a constant of the enum the parameter names; enum choices are written in lower case.
 */
public record Param(String name, Kind kind, double min, double max, Object defaultValue,
                    Class<? extends Enum<?>> enumType, String unit, String description) {

    public enum Kind { INT, DOUBLE, ENUM, BOOLEAN }

    public Param {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(description, "description");
        unit = unit == null ? "" : unit;
        check(kind, min, max, defaultValue, enumType, name);
    }

    public static Param ofInt(String name, int min, int max, int def, String unit, String description) {
        return new Param(name, Kind.INT, min, max, def, null, unit, description);
    }

    public static Param ofDouble(String name, double min, double max, double def, String unit, String description) {
        return new Param(name, Kind.DOUBLE, min, max, def, null, unit, description);
    }

    public static <E extends Enum<E>> Param ofEnum(String name, Class<E> type, E def, String description) {
        return new Param(name, Kind.ENUM, 0, 0, def, type, "", description);
    }

    public static Param ofBoolean(String name, boolean def, String description) {
        return new Param(name, Kind.BOOLEAN, 0, 1, def, null, "", description);
    }

    /** The lower-case names an enum parameter accepts, in declaration order; empty for other kinds. */
    public List<String> choices() {
        List<String> out = new ArrayList<>();
        if (enumType != null) for (Enum<?> e : enumType.getEnumConstants()) out.add(e.name().toLowerCase(Locale.ROOT));
        return out;
    }

    /** Reads a value written by {@link #format}; throws IllegalArgumentException naming the parameter and the accepted values. */
    public Object parse(String text) {
        String t = text == null ? "" : text.trim();
        switch (kind) {
            case INT -> {
                int v;
                try {
                    v = Integer.parseInt(t);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(name + ": '" + t + "' is not a whole number");
                }
                return validate(v);
            }
            case DOUBLE -> {
                double v;
                try {
                    v = Double.parseDouble(t);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(name + ": '" + t + "' is not a number");
                }
                return validate(v);
            }
            case BOOLEAN -> {
                if (t.equalsIgnoreCase("true")) return Boolean.TRUE;
                if (t.equalsIgnoreCase("false")) return Boolean.FALSE;
                throw new IllegalArgumentException(name + ": '" + t + "' is not true or false");
            }
            default -> {
                for (Enum<?> e : enumType.getEnumConstants())
                    if (e.name().equalsIgnoreCase(t) || e.name().replace("_", "").equalsIgnoreCase(t)) return e;
                throw new IllegalArgumentException(name + ": '" + t + "' is not one of " + String.join(", ", choices()));
            }
        }
    }

    /** The text form of a value, as chain files hold it. */
    public String format(Object value) {
        validate(value);
        if (value instanceof Enum<?> e) return e.name().toLowerCase(Locale.ROOT);
        return String.valueOf(value);
    }

    /** Returns {@code value} when it fits this parameter, else throws naming the parameter and the range. */
    public Object validate(Object value) {
        String problem = problem(kind, min, max, value, enumType);
        if (problem != null) throw new IllegalArgumentException(name + ": " + problem);
        return value;
    }

    /** A one-line range text for help screens, e.g. "1..32 px" or "box|gaussian". */
    public String rangeText() {
        return switch (kind) {
            case INT -> (int) min + ".." + (int) max + (unit.isEmpty() ? "" : " " + unit);
            case DOUBLE -> fmt(min) + ".." + fmt(max) + (unit.isEmpty() ? "" : " " + unit);
            case BOOLEAN -> "true|false";
            case ENUM -> String.join("|", choices());
        };
    }

    private static String fmt(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e9 ? Long.toString((long) d) : Double.toString(d);
    }

    private static void check(Kind kind, double min, double max, Object def, Class<? extends Enum<?>> enumType, String name) {
        if (kind == Kind.ENUM && enumType == null) throw new IllegalArgumentException(name + ": an enum parameter needs its enum type");
        if (!(min <= max)) throw new IllegalArgumentException(name + ": range " + min + ".." + max + " is empty");
        String problem = problem(kind, min, max, def, enumType);
        if (problem != null) throw new IllegalArgumentException(name + ": default " + problem);
    }

    static String problem(Kind kind, double min, double max, Object value, Class<? extends Enum<?>> enumType) {
        switch (kind) {
            case INT -> {
                if (!(value instanceof Integer i)) return "expected a whole number, got " + value;
                if (i < min || i > max) return i + " lies outside " + (int) min + ".." + (int) max;
            }
            case DOUBLE -> {
                if (!(value instanceof Double d)) return "expected a number, got " + value;
                if (!Double.isFinite(d) || d < min || d > max) return d + " lies outside " + fmt(min) + ".." + fmt(max);
            }
            case BOOLEAN -> {
                if (!(value instanceof Boolean)) return "expected true or false, got " + value;
            }
            case ENUM -> {
                if (!enumType.isInstance(value)) return "expected one of " + enumType.getSimpleName() + ", got " + value;
            }
        }
        return null;
    }
}
