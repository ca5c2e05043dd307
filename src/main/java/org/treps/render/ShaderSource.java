package org.treps.render;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Reads the GLSL files that ship under /shaders on the classpath (the top-level shaders/ folder). GLSL 1.20 has
 * no include, so this loader splices one: a line {@code #include "name"} is replaced by that file's text (each file
 * at most once per shader, so a shared part cannot be pasted twice). The lit models use it to share lit.glsl.
 */
public final class ShaderSource {
    /** The vertex shader every model shares. */
    public static final String VERTEX = "canvas.vert";

    private static final Pattern INCLUDE = Pattern.compile("(?m)^[ \\t]*#include[ \\t]+\"([A-Za-z0-9_.]+)\"[ \\t]*$");

    private ShaderSource() {}

    public static String vertex() { return read(VERTEX); }

    /** The fragment shader of {@code shading}, looping over up to {@link Lighting#MAX_LIGHTS} lights. */
    public static String fragment(Shading shading) { return fragment(shading, Lighting.MAX_LIGHTS); }

    /**
     * The fragment shader of {@code shading} compiled for at most {@code lightSlots} lights: the define fixes the
     * light loop's bound, so the compiler unrolls it (on llvmpipe a 4-slot loop costs as much with one light as with four).
     */
    public static String fragment(Shading shading, int lightSlots) { return fragment(shading, lightSlots, List.of()); }

    /**
     * As {@link #fragment(Shading, int)} with extra {@code #define NAME} lines (the relief features,
     * docs/rendering.md); each becomes a compile-time switch, so a frame pays only for what it uses.
     */
    public static String fragment(Shading shading, int lightSlots, List<String> defines) {
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader; it runs on texture combiners");
        if (lightSlots < 1 || lightSlots > Lighting.MAX_LIGHTS)
            throw new IllegalArgumentException("light slots must lie in 1.." + Lighting.MAX_LIGHTS + ", was " + lightSlots);
        String source = withIncludes(shading.shaderName() + ".frag");
        int firstLineEnd = source.indexOf('\n') + 1;   // #define may only follow #version
        StringBuilder head = new StringBuilder("#define LIGHT_SLOTS ").append(lightSlots).append('\n');
        for (String d : defines) {
            if (!d.matches("[A-Z_][A-Z0-9_]*")) throw new IllegalArgumentException("not a define name: " + d);
            head.append("#define ").append(d).append('\n');
        }
        return source.substring(0, firstLineEnd) + head + source.substring(firstLineEnd);
    }

    /** {@code name} with every {@code #include "file"} line replaced by that file (itself expanded), once per file. */
    public static String withIncludes(String name) { return expand(name, new ArrayList<>()); }

    private static String expand(String name, List<String> seen) {
        seen.add(name);
        String text = read(name);
        Matcher m = INCLUDE.matcher(text);
        StringBuilder out = new StringBuilder();
        while (m.find()) {
            String file = m.group(1);
            String body = seen.contains(file) ? "// " + file + " is already included\n" : expand(file, seen);
            m.appendReplacement(out, Matcher.quoteReplacement("// ---- begin " + file + "\n" + body + "// ---- end " + file));
        }
        m.appendTail(out);
        return out.toString();
    }

    public static String read(String name) {
        try (InputStream in = ShaderSource.class.getResourceAsStream("/shaders/" + name)) {
            if (in == null) throw new IllegalStateException("shader /shaders/" + name + " is missing from the classpath");
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read shader " + name, e);
        }
    }
}
