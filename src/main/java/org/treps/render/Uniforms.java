package org.treps.render;

import java.util.ArrayList;
import java.util.List;

/**
 * The uniform values a fragment shader needs, worked out once from a {@link Lighting} so that the
 * OSMesa and Java 3D hosts set exactly the same numbers. Texture units: colour 0, normals 1.
 */
public final class Uniforms {
    public static final int COLOUR_UNIT = 0, NORMAL_UNIT = 1;

    /** One uniform: an int (samplers, counts), a float, or {@code values.length / 3} vec3s. */
    public record Value(String name, Kind kind, float[] values) {}

    public enum Kind { INT, FLOAT, VEC3, VEC3_ARRAY }

    private Uniforms() {}

    /** The uniforms {@code shading}'s fragment shader declares, for a canvas of {@code space}. */
    public static List<Value> of(Shading shading, Lighting lighting, CanvasSpace space) {
        List<Value> out = new ArrayList<>();
        out.add(new Value("colourMap", Kind.INT, new float[] {COLOUR_UNIT}));
        if (shading == Shading.FLAT || !shading.usesShader()) return out;
        out.add(new Value("normalMap", Kind.INT, new float[] {NORMAL_UNIT}));
        int count = lighting.lights().size();
        // arrays as long as the lights: the shaders are compiled with LIGHT_SLOTS = the light count
        float[] pos = new float[3 * count];
        float[] col = new float[3 * count];
        for (int i = 0; i < count; i++) {
            Light l = lighting.lights().get(i);
            if (l.directional())
                throw new IllegalArgumentException("the GPU shaders take point lights only; light " + (i + 1) + " is directional");
            double[] p = space.light(l);
            for (int k = 0; k < 3; k++) pos[3 * i + k] = (float) p[k];
            col[3 * i] = (float) l.red();
            col[3 * i + 1] = (float) l.green();
            col[3 * i + 2] = (float) l.blue();
        }
        out.add(new Value("lightCount", Kind.INT, new float[] {count}));
        out.add(new Value("lightPos", Kind.VEC3_ARRAY, pos));
        out.add(new Value("lightColour", Kind.VEC3_ARRAY, col));
        double[] v = space.viewer(lighting);
        out.add(new Value("viewerPos", Kind.VEC3, new float[] {(float) v[0], (float) v[1], (float) v[2]}));
        out.add(scalar("aspect", space.aspect()));
        out.add(scalar("ambient", lighting.ambient()));
        out.add(scalar("diffuse", lighting.diffuse()));
        out.add(scalar("specular", lighting.specular()));
        out.add(scalar("attenuationRadius", lighting.attenuationRadius()));
        out.add(scalar("bumpStrength", lighting.bumpStrength()));
        if (shading == Shading.COOK_TORRANCE) {
            out.add(scalar("roughness", lighting.roughness()));
            out.add(scalar("f0", lighting.f0()));
        } else {
            out.add(scalar("shininess", lighting.shininess()));
        }
        return out;
    }

    private static Value scalar(String name, double v) { return new Value(name, Kind.FLOAT, new float[] {(float) v}); }
}
