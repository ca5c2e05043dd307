package org.treps.render.offscreen;

import static org.lwjgl.opengl.GL20.*;

import java.util.List;
import org.treps.render.Shading;
import org.treps.render.Uniforms;

/** A linked GLSL program and the uniform setter that speaks {@link Uniforms}. */
record ShaderProgram(int id) {
    static ShaderProgram compile(Shading shading, String vertex, String fragment) {
        int vs = stage(GL_VERTEX_SHADER, vertex, shading + " vertex shader");
        int fs = stage(GL_FRAGMENT_SHADER, fragment, shading + " fragment shader");
        int program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        if (glGetProgrami(program, GL_LINK_STATUS) == 0)
            throw new IllegalStateException(shading + " shaders do not link: " + glGetProgramInfoLog(program));
        return new ShaderProgram(program);
    }

    private static int stage(int type, String source, String what) {
        int shader = glCreateShader(type);
        glShaderSource(shader, source);
        glCompileShader(shader);
        if (glGetShaderi(shader, GL_COMPILE_STATUS) == 0)
            throw new IllegalStateException(what + " does not compile: " + glGetShaderInfoLog(shader));
        return shader;
    }

    void set(List<Uniforms.Value> values) {
        for (Uniforms.Value v : values) {
            int at = glGetUniformLocation(id, v.name());
            if (at < 0) continue;   // the compiler dropped a uniform this shader does not use
            float[] f = v.values();
            switch (v.kind()) {
                case INT -> glUniform1i(at, (int) f[0]);
                case FLOAT -> glUniform1f(at, f[0]);
                case VEC2 -> glUniform2f(at, f[0], f[1]);
                case VEC3 -> glUniform3f(at, f[0], f[1], f[2]);
                case VEC3_ARRAY -> glUniform3fv(at, f);
            }
        }
    }

    void delete() { glDeleteProgram(id); }
}
