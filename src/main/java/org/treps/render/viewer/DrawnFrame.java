package org.treps.render.viewer;

import com.jogamp.opengl.GL2ES2;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.treps.render.Uniforms;

/**
 * What one off-screen frame was drawn with, read back from GL on Java 3D's renderer thread: the program's uniforms by
 * name (arrays as one run of floats). A viewer compares it with the uniforms it sets now to know whether a frame shows
 * its current state (the head's eye, the highlight's viewer, the lights), rather than assuming how many frames a
 * scene-graph change takes to reach GL.
 *
 * @param number   frames drawn on the canvas so far, this one included
 * @param uniforms the active uniforms of the program bound at the end of the frame; empty when none was (Gouraud)
 */
public record DrawnFrame(long number, Map<String, float[]> uniforms) {
    public DrawnFrame {
        uniforms = Collections.unmodifiableMap(new LinkedHashMap<>(uniforms));
    }

    /** Reads the active uniforms of the program bound in {@code gl}'s current context (renderer thread only). */
    static DrawnFrame readCurrentProgram(GL2ES2 gl, long number) {
        int[] at = new int[1];
        gl.glGetIntegerv(GL2ES2.GL_CURRENT_PROGRAM, at, 0);
        int program = at[0];
        Map<String, float[]> out = new LinkedHashMap<>();
        if (program == 0) return new DrawnFrame(number, out);
        gl.glGetProgramiv(program, GL2ES2.GL_ACTIVE_UNIFORMS, at, 0);
        int count = at[0];
        int[] length = new int[1], size = new int[1], type = new int[1];
        byte[] name = new byte[256];
        for (int i = 0; i < count; i++) {
            gl.glGetActiveUniform(program, i, name.length, length, 0, size, 0, type, 0, name, 0);
            String base = new String(name, 0, length[0], java.nio.charset.StandardCharsets.US_ASCII).replace("[0]", "");
            int components = components(type[0]);
            float[] values = new float[components * size[0]];
            float[] one = new float[16];
            for (int k = 0; k < size[0]; k++) {
                int location = gl.glGetUniformLocation(program, size[0] > 1 ? base + "[" + k + "]" : base);
                if (location < 0) continue;
                gl.glGetUniformfv(program, location, one, 0);
                System.arraycopy(one, 0, values, k * components, components);
            }
            out.put(base, values);
        }
        return new DrawnFrame(number, out);
    }

    private static int components(int type) {
        return switch (type) {
            case GL2ES2.GL_FLOAT_VEC2, GL2ES2.GL_INT_VEC2 -> 2;
            case GL2ES2.GL_FLOAT_VEC3, GL2ES2.GL_INT_VEC3 -> 3;
            case GL2ES2.GL_FLOAT_VEC4, GL2ES2.GL_INT_VEC4 -> 4;
            default -> 1;   // float, int, bool, samplers
        };
    }

    /**
     * Whether this frame was drawn with every one of {@code expected} (a uniform the program lacks, or one of another
     * value, says the frame still showed an earlier state or variant).
     */
    public boolean drewWith(List<Uniforms.Value> expected) {
        return mismatch(expected) == null;
    }

    /** The first of {@code expected} this frame was not drawn with, as "name: drawn [..], set [..]", or null. */
    public String mismatch(List<Uniforms.Value> expected) {
        for (Uniforms.Value u : expected) {
            float[] got = uniforms.get(u.name());
            if (got == null) return u.name() + ": not in the program drawn";
            if (got.length < u.values().length) return u.name() + ": drawn " + Arrays.toString(got) + ", set " + Arrays.toString(u.values());
            for (int k = 0; k < u.values().length; k++)
                if (Math.abs(got[k] - u.values()[k]) > 1e-6f * Math.max(1, Math.abs(u.values()[k])))
                    return u.name() + ": drawn " + Arrays.toString(got) + ", set " + Arrays.toString(u.values());
        }
        return null;
    }
}
