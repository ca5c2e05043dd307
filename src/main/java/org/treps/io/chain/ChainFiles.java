package org.treps.io.chain;

import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.simpleframework.xml.Serializer;
import org.simpleframework.xml.core.Persister;
import org.simpleframework.xml.stream.Format;
import org.treps.filters.Filter;
import org.treps.filters.FilterChain;
import org.treps.filters.FilterType;
import org.treps.filters.Filters;
import org.treps.filters.Param;
import org.treps.filters.StrokeFilter;
import org.treps.filters.TextureFilter;
import org.treps.io.AtomicFiles;
import org.treps.model.BadInputException;

/**
 * Reads and writes filter chains as XML (Simple XML), e.g.
 * <pre>{@code
 * <chain version="1" strokeAlpha="0.5">
 *   <strokes>
 *     <filter name="Blur"><param name="level" value="2"/></filter>
 *   </strokes>
 *   <texture>
 *     <filter name="Emboss" enabled="false"/>
 *     <filter name="NormalMap"/>
 *   </texture>
 * </chain>
 * }</pre>
 * Filters and parameters are mapped through the {@link Filters} registry, so every filter round-trips;
 * a parameter left out takes its default. A switched-off filter carries {@code enabled="false"}; without
 * the attribute a filter is on, so files written before it existed read as before (still version 1).
 * Errors name the element and the problem.
 */
public final class ChainFiles {
    /** The schema version this code writes and the newest it reads. */
    public static final int VERSION = 1;

    private static final Pattern SIMPLE_PROBLEM = Pattern.compile("(Element|Attribute) '([^']+)' does not have a match.*?line (\\d+)");

    /** The first element after the prolog and comments; Simple XML itself ignores the root's name. */
    private static final Pattern ROOT = Pattern.compile("\\A(?:\\s|<\\?.*?\\?>|<!--.*?-->)*<([^\\s/>!?]+)", Pattern.DOTALL);

    private static final int MAX_QUOTED = 120;

    private ChainFiles() {}

    public static FilterChain read(Path file) {
        byte[] bytes;
        try {
            if (Files.isRegularFile(file) && Files.size(file) > SafeXmlText.MAX_BYTES)
                throw new BadInputException(file, "chain file is larger than " + SafeXmlText.MAX_BYTES + " bytes");
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new BadInputException(file, "file not found", e);
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read (" + e.getMessage() + ")", e);
        }
        return fromXml(SafeXmlText.decode(bytes, file), file);
    }

    /** Reads a chain from a stream (a classpath resource); {@code source} names it in messages. */
    public static FilterChain read(InputStream in, Path source) throws IOException {
        byte[] bytes = in.readNBytes(SafeXmlText.MAX_BYTES + 1);
        return fromXml(SafeXmlText.decode(bytes, source), source);
    }

    /** Writes {@code chain} to {@code file} atomically; never over one of {@code inputs}. */
    public static void write(FilterChain chain, Path file, Path... inputs) {
        String xml = toXml(chain);
        AtomicFiles.write(file, temp -> {
            Files.writeString(temp, xml, StandardCharsets.UTF_8);
        }, inputs);
    }

    public static String toXml(FilterChain chain) {
        ChainXml x = new ChainXml();
        x.version = VERSION;
        x.strokeAlpha = Double.toString(chain.strokeAlpha());
        x.strokes = toXml(chain.strokeFilters(), chain.disabledStrokes());
        x.texture = toXml(chain.textureFilters(), chain.disabledTextures());
        StringWriter out = new StringWriter();
        try {
            serializer().write(x, out);
        } catch (Exception e) {
            throw new IllegalStateException("cannot serialise " + chain, e);
        }
        return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + out + "\n";
    }

    /** Parses chain XML text that has passed {@link SafeXmlText}; {@code source} names it in messages (may be null). */
    static FilterChain fromXml(String text, Path source) {
        Matcher root = ROOT.matcher(text);
        if (root.find() && !root.group(1).equals("chain"))
            throw new BadInputException(source, "the root element is <" + root.group(1) + ">, not <chain>; this is not a chain file");
        ChainXml x;
        try {
            x = serializer().read(ChainXml.class, new StringReader(text), true);
        } catch (Exception e) {
            throw new BadInputException(source, clip(describe(e)), e);
        }
        return toChain(x, source);
    }

    /** The chain a parsed file describes, after the checks every chain file gets (Simple XML's or {@link PresetXml}'s). */
    static FilterChain toChain(ChainXml x, Path source) {
        if (x.version == null) throw new BadInputException(source, "<chain>: the version attribute is missing (this TRePS writes version=\"" + VERSION + "\")");
        if (x.version < 1 || x.version > VERSION)
            throw new BadInputException(source, "<chain>: version " + x.version + " is not one this TRePS reads (1.." + VERSION + ")");
        double alpha = FilterChain.DEFAULT_STROKE_ALPHA;
        if (x.strokeAlpha != null) {
            try {
                alpha = Double.parseDouble(x.strokeAlpha.trim());
            } catch (NumberFormatException e) {
                throw new BadInputException(source, "<chain>: strokeAlpha '" + clip(x.strokeAlpha) + "' is not a number");
            }
        }
        List<StrokeFilter> strokes = new ArrayList<>();
        Set<Integer> strokesOff = new HashSet<>(), textureOff = new HashSet<>();
        for (Filter f : fromXml(x.strokes, "strokes", source, strokesOff)) {
            if (!(f instanceof StrokeFilter s) || !f.type().stroke())
                throw new BadInputException(source, "<strokes>: " + f.name() + " cannot run on strokes, only on the whole height field (move it to <texture>)");
            strokes.add(s);
        }
        List<TextureFilter> texture = new ArrayList<>();
        for (Filter f : fromXml(x.texture, "texture", source, textureOff)) {
            if (!(f instanceof TextureFilter t) || !f.type().texture())
                throw new BadInputException(source, "<texture>: " + f.name() + " runs only on strokes (move it to <strokes>)");
            texture.add(t);
        }
        try {
            return new FilterChain(strokes, texture, alpha, strokesOff, textureOff);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(source, "<chain>: " + e.getMessage(), e);
        }
    }

    private static List<ChainXml.FilterXml> toXml(List<? extends Filter> filters, Set<Integer> off) {
        List<ChainXml.FilterXml> out = new ArrayList<>();
        for (int i = 0; i < filters.size(); i++) {
            Filter f = filters.get(i);
            FilterType<?> type = f.type();
            ChainXml.FilterXml fx = new ChainXml.FilterXml(type.name());
            if (off.contains(i)) fx.enabled = "false";
            for (Map.Entry<String, Object> e : type.valuesOf(f).entrySet())
                fx.params.add(new ChainXml.ParamXml(e.getKey(), type.param(e.getKey()).format(e.getValue())));
            out.add(fx);
        }
        return out;
    }

    /** The section's filters in order; the positions of those switched off go into {@code off}. */
    private static List<Filter> fromXml(List<ChainXml.FilterXml> list, String section, Path source, Set<Integer> off) {
        List<Filter> out = new ArrayList<>();
        if (list == null) return out;
        int n = 0;
        for (ChainXml.FilterXml fx : list) {
            n++;
            String where = "<" + section + "> filter " + n;
            if (fx.name == null || fx.name.isBlank()) throw new BadInputException(source, where + ": the name attribute is missing");
            FilterType<?> type = Filters.byName(fx.name.trim());
            if (type == null)
                throw new BadInputException(source, where + ": unknown filter '" + clip(fx.name) + "'; known filters are " + String.join(", ", Filters.names()));
            where = "<" + section + "> <filter name=\"" + type.name() + "\">";
            if (!enabled(fx.enabled, where, source)) off.add(n - 1);
            Map<String, Object> values = new LinkedHashMap<>();
            for (ChainXml.ParamXml px : fx.params == null ? List.<ChainXml.ParamXml>of() : fx.params) {
                if (px.name == null) throw new BadInputException(source, where + ": a <param> has no name attribute");
                Param p = type.param(px.name);
                if (p == null) throw new BadInputException(source, where + ": unknown parameter '" + clip(px.name) + "'" + known(type));
                if (values.containsKey(p.name())) throw new BadInputException(source, where + ": parameter '" + p.name() + "' is given twice");
                if (px.value == null) throw new BadInputException(source, where + ": parameter '" + p.name() + "' has no value attribute");
                try {
                    values.put(p.name(), p.parse(px.value));
                } catch (IllegalArgumentException e) {
                    throw new BadInputException(source, where + ": parameter " + clip(e.getMessage()), e);
                }
            }
            try {
                out.add(type.create(values));
            } catch (IllegalArgumentException e) {
                throw new BadInputException(source, where + ": " + e.getMessage(), e);
            }
        }
        return out;
    }

    private static boolean enabled(String text, String where, Path source) {
        if (text == null) return true;
        return switch (text.trim()) {
            case "true" -> true;
            case "false" -> false;
            default -> throw new BadInputException(source, where + ": enabled '" + clip(text) + "' is neither true nor false");
        };
    }

    /** A value from the file, cut short for a message: a hostile file must not turn the one-line error into megabytes. */
    private static String clip(String text) {
        if (text == null || text.length() <= MAX_QUOTED) return text;
        return text.substring(0, MAX_QUOTED) + "... (" + text.length() + " characters)";
    }

    private static String known(FilterType<?> type) {
        List<String> names = new ArrayList<>();
        for (Param p : type.params()) names.add(p.name());
        return names.isEmpty() ? "; it takes no parameters" : "; it takes " + String.join(", ", names);
    }

    private static String describe(Exception e) {
        String m = String.valueOf(e.getMessage());
        Matcher match = SIMPLE_PROBLEM.matcher(m);
        if (match.find())
            return "line " + match.group(3) + ": unexpected " + match.group(1).toLowerCase() + " '" + match.group(2) + "'";
        Throwable root = e;
        while (root.getCause() != null) root = root.getCause();
        String r = root.getMessage() == null ? root.getClass().getSimpleName() : root.getMessage();
        return "not a chain file: " + r.replaceAll("\\s+", " ").trim();
    }

    private static Serializer serializer() {
        return new Persister(new Format(2));
    }
}
