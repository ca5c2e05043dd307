package org.treps.render;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;

/** Reads the GLSL files that ship under /shaders on the classpath (the top-level shaders/ folder). */
public final class ShaderSource {
    /** The vertex shader every model shares. */
    public static final String VERTEX = "canvas.vert";

    private ShaderSource() {}

    public static String vertex() { return read(VERTEX); }

    /** The fragment shader of {@code shading}, looping over up to {@link Lighting#MAX_LIGHTS} lights. */
    public static String fragment(Shading shading) { return fragment(shading, Lighting.MAX_LIGHTS); }

    /**
     * The fragment shader of {@code shading} compiled for at most {@code lightSlots} lights: the define fixes the
     * light loop's bound, so the compiler unrolls it (on llvmpipe a 4-slot loop costs as much with one light as with four).
     */
    public static String fragment(Shading shading, int lightSlots) {
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader; it runs on texture combiners");
        if (lightSlots < 1 || lightSlots > Lighting.MAX_LIGHTS)
            throw new IllegalArgumentException("light slots must lie in 1.." + Lighting.MAX_LIGHTS + ", was " + lightSlots);
        String source = read(shading.shaderName() + ".frag");
        int firstLineEnd = source.indexOf('\n') + 1;   // #define may only follow #version
        return source.substring(0, firstLineEnd) + "#define LIGHT_SLOTS " + lightSlots + "\n" + source.substring(firstLineEnd);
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
