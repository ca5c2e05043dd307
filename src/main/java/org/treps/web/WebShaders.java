package org.treps.web;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.treps.render.ShaderSource;
import org.treps.render.Shading;

/**
 * The page's GLSL ES 3.00 shaders, made from the very files under shaders/ that the desktop hosts compile (includes
 * spliced by {@link ShaderSource}), so a change to lit.glsl reaches the page with the next export and the lighting
 * never forks. The translation is mechanical: {@code #version 120} becomes {@code #version 300 es} with highp
 * defaults, {@code varying} becomes {@code in} or {@code out}, {@code texture2D} becomes {@code texture}, and the
 * fixed-function built-ins GLSL ES lacks become declared inputs and uniforms of the same meaning. A built-in the
 * table does not know stops the export rather than reach the browser as a compile error.
 */
public final class WebShaders {
    /** The lit models the page offers (flat and Gouraud show no relief and no light to move). */
    public static final List<Shading> MODELS = List.of(Shading.PHONG, Shading.BLINN_PHONG, Shading.COOK_TORRANCE);

    /**
     * The built-ins of the desktop's {@code #version 120} vertex shader, and what the page declares for each, in this
     * order: Map.of's order changes from run to run, and with it the bytes of shaders.js (two exports of one painting differed).
     */
    static final Map<String, String> VERTEX_BUILT_INS = inOrder(
            "gl_Vertex", "in vec4 trepsVertex;",
            "gl_MultiTexCoord0", "in vec4 trepsTexCoord0;",
            "gl_ModelViewProjectionMatrix", "uniform mat4 trepsModelViewProjection;");

    private static Map<String, String> inOrder(String... keysAndValues) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < keysAndValues.length; i += 2) m.put(keysAndValues[i], keysAndValues[i + 1]);
        return Collections.unmodifiableMap(m);
    }

    /** Built-ins that GLSL ES 3.00 has with the same meaning. */
    private static final List<String> ES_BUILT_INS = List.of("gl_Position", "gl_FragCoord", "gl_FrontFacing", "gl_PointCoord");

    /** The fragment output that stands for gl_FragColor. */
    static final String FRAGMENT_OUT = "trepsFragColour";

    private static final Pattern BUILT_IN = Pattern.compile("\\bgl_[A-Za-z0-9_]+");
    private static final String ES_HEAD = "#version 300 es\n";
    private static final String PRECISION = "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";

    private WebShaders() {}

    /** The vertex shader every model shares, in GLSL ES 3.00. */
    public static String vertex() {
        String s = header(ShaderSource.vertex(), ShaderSource.VERTEX);
        StringBuilder declarations = new StringBuilder();
        for (Map.Entry<String, String> e : VERTEX_BUILT_INS.entrySet()) {
            String esName = e.getValue().replaceAll(".* (\\w+);", "$1");
            if (Pattern.compile("\\b" + e.getKey() + "\\b").matcher(s).find()) {
                s = s.replaceAll("\\b" + e.getKey() + "\\b", esName);
                declarations.append(e.getValue()).append('\n');
            }
        }
        s = s.replaceAll("\\bvarying\\b", "out");
        s = insertAfterVersion(s, PRECISION + declarations);
        refuseUnknownBuiltIns(s, ShaderSource.VERTEX);
        return s;
    }

    /**
     * The fragment shader of {@code shading} in GLSL ES 3.00, without any {@code #define}: the page adds
     * {@code LIGHT_SLOTS} and the variant's switches after the first line, as {@code ShaderSource.fragment} does.
     */
    public static String fragment(Shading shading) {
        if (!MODELS.contains(shading)) throw new IllegalArgumentException(shading + " is not a lit model the page draws");
        String file = shading.shaderName() + ".frag";
        String s = header(ShaderSource.withIncludes(file), file);
        s = s.replaceAll("\\bvarying\\b", "in");
        s = s.replaceAll("\\btexture2D\\s*\\(", "texture(");
        s = s.replaceAll("\\bgl_FragColor\\b", FRAGMENT_OUT);
        s = insertAfterVersion(s, PRECISION + "out vec4 " + FRAGMENT_OUT + ";\n");
        refuseUnknownBuiltIns(s, file);
        return s;
    }

    /** Every shader the page needs, by the name the page looks it up under (the model's CLI name, and "vertex"). */
    public static Map<String, String> all() {
        Map<String, String> out = new LinkedHashMap<>();
        out.put("vertex", vertex());
        for (Shading s : MODELS) out.put(s.cliName(), fragment(s));
        return out;
    }

    private static String header(String source, String file) {
        if (!source.startsWith("#version 120\n"))
            throw new IllegalStateException("shaders/" + file + " must start with #version 120 to be translated for the web page");
        return ES_HEAD + source.substring("#version 120\n".length());
    }

    /** {@code text} right after the {@code #version} line, where the defines the page adds also go (before it). */
    private static String insertAfterVersion(String s, String text) { return ES_HEAD + text + s.substring(ES_HEAD.length()); }

    private static void refuseUnknownBuiltIns(String s, String file) {
        Matcher m = BUILT_IN.matcher(s.replaceAll("//[^\n]*", ""));
        while (m.find()) {
            if (!ES_BUILT_INS.contains(m.group()))
                throw new IllegalStateException("shaders/" + file + " uses " + m.group() + ", which GLSL ES 3.00 lacks and WebShaders does not translate");
        }
    }
}
