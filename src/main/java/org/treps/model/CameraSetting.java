package org.treps.model;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * One head-tracking setting, described once: its field name, properties key, label, kind, range or choices,
 * default, step and documentation. {@link CameraSettings} holds the values; the properties file, validation,
 * the calibration dialog's form and the table in docs/head-tracking.md are all driven by these descriptions.
 * Values are Integer, Double, Boolean, or a constant of the enum the setting names.
 *
 * @param index  position in {@link CameraSettings#SETTINGS}
 * @param name   the accessor's name ({@code trackingSize}); the dialog's control is named "camera." + name
 * @param key    the properties key ({@code tracking.size})
 * @param what   the words an error message uses ("tracking size")
 * @param minOpen whether min itself is excluded
 * @param step   the dialog's spinner step (numbers only)
 * @param unit   shown after a range ("s", "degrees"); empty for none
 */
public record CameraSetting<T>(int index, String name, String key, String what, Kind kind, Class<T> type, T defaultValue,
                               double min, boolean minOpen, double max, double step, String unit, String doc) {

    public enum Kind { INT, DOUBLE, BOOLEAN, ENUM, WINDOW_SIZE }

    public CameraSetting {
        Objects.requireNonNull(name);
        Objects.requireNonNull(key);
        Objects.requireNonNull(doc);
        if (!type.isInstance(defaultValue)) throw new IllegalArgumentException(name + ": default is not a " + type.getSimpleName());
    }

    /** The enum constants (or window sizes) a choice accepts, in declaration order; empty for numbers and booleans. */
    public List<T> choices() {
        List<T> out = new ArrayList<>();
        if (type.isEnum()) out.addAll(List.of(type.getEnumConstants()));
        return out;
    }

    /** How the value is written in the properties file: enums in lower case with '-', window sizes as "320x240". */
    public String format(Object value) {
        T v = type.cast(value);
        if (v instanceof Enum<?> e && kind == Kind.ENUM) return e.name().toLowerCase(Locale.ROOT).replace('_', '-');
        return v.toString();
    }

    /** Reads a value as written by {@link #format} (enums also with '_' and in any case); then {@link #check}s it. */
    public T parse(String text) {
        String t = text.trim();
        Object v = switch (kind) {
            case INT -> {
                try {
                    yield Integer.parseInt(t);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("not a whole number");
                }
            }
            case DOUBLE -> {
                try {
                    yield Double.parseDouble(t);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("not a number");
                }
            }
            case BOOLEAN -> switch (t.toLowerCase(Locale.ROOT)) {
                case "true", "yes", "on", "1" -> true;
                case "false", "no", "off", "0" -> false;
                default -> throw new IllegalArgumentException("not true or false");
            };
            case WINDOW_SIZE -> CameraSettings.WindowSize.parse(t);
            case ENUM -> {
                String upper = t.toUpperCase(Locale.ROOT).replace('-', '_');
                for (T c : choices()) if (((Enum<?>) c).name().equals(upper)) yield c;
                throw new IllegalArgumentException("not one of " + String.join(", ", choices().stream().map(this::format).toList()));
            }
        };
        return check(v);
    }

    /** The value, or a BadInputException "camera settings: what v is out of range (range)". */
    public T check(Object value) {
        if (!type.isInstance(value)) throw new BadInputException("camera settings: " + what + " must be set");
        if (kind == Kind.INT || kind == Kind.DOUBLE) {
            double v = ((Number) value).doubleValue();
            boolean low = minOpen ? v > min : v >= min;
            if (!(low && v <= max)) {
                String shown = v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v) : Double.toString(v);
                throw new BadInputException("camera settings: " + what + " " + shown + " is out of range (" + range() + ")");
            }
        }
        return type.cast(value);
    }

    /** "0..255", "at least 20", "more than 0 and at most 1 s"; for choices, the accepted names. */
    public String range() {
        String u = unit.isEmpty() ? "" : " " + unit;
        return switch (kind) {
            case INT, DOUBLE -> Double.isInfinite(max) ? (minOpen ? "more than " : "at least ") + num(min) + u
                    : minOpen ? "more than " + num(min) + " and at most " + num(max) + u : num(min) + ".." + num(max) + u;
            case BOOLEAN -> "true, false";
            case ENUM, WINDOW_SIZE -> String.join(", ", choices().stream().map(this::format).toList());
        };
    }

    static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v) : Double.toString(v);
    }
}
