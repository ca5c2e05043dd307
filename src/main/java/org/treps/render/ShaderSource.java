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

    /** The fragment shader of {@code shading}. */
    public static String fragment(Shading shading) {
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader; it runs on texture combiners");
        return read(shading.shaderName() + ".frag");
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
