package org.treps.render;

import java.util.ArrayList;
import java.util.List;

/**
 * The uniform values a fragment shader needs, worked out once from a {@link Lighting} so that the
 * OSMesa and Java 3D hosts set exactly the same numbers. Texture units: colour 0, normals 1 (with the height in
 * alpha when a relief is drawn), horizons 2 and 3.
 */
public final class Uniforms {
    public static final int COLOUR_UNIT = 0, NORMAL_UNIT = 1, HORIZON_LOW_UNIT = 2, HORIZON_HIGH_UNIT = 3;

    /** One uniform: an int (samplers, counts), a float, or {@code values.length / 3} vec3s. */
    public record Value(String name, Kind kind, float[] values) {}

    public enum Kind { INT, FLOAT, VEC2, VEC3, VEC3_ARRAY }

    /** The eye distance (canvas widths) that stands for "head-on": its parallax is far below a texel. */
    static final double HEAD_ON = 1e7;

    private Uniforms() {}

    /** The uniforms of {@code shading}'s default variant for {@code lighting} (no relief), for a canvas of {@code space}. */
    public static List<Value> of(Shading shading, Lighting lighting, CanvasSpace space) {
        return of(ShaderVariant.of(shading, lighting, Relief.NONE), lighting, space, Relief.NONE, null);
    }

    /**
     * Exactly the uniforms that {@code variant}'s program declares and uses (a host that names an unused one gets
     * Java 3D's "Attribute name lookup failed"), for {@code lighting}, {@code relief} and {@code maps} as uploaded
     * ({@code maps} may be null only when the variant uses no height).
     */
    public static List<Value> of(ShaderVariant variant, Lighting lighting, CanvasSpace space, Relief relief, ReliefMaps maps) {
        List<Value> out = new ArrayList<>();
        boolean normalsOnly = variant.mode() == RenderMode.Kind.NORMALS;
        // the normals mode shows no colour, and specular enhancement paints the canvas grey
        if (!normalsOnly && variant.mode() != RenderMode.Kind.SPECULAR_ENHANCEMENT) out.add(new Value("colourMap", Kind.INT, new float[] {COLOUR_UNIT}));
        if (variant.shading() == Shading.FLAT) return out;
        out.add(new Value("normalMap", Kind.INT, new float[] {NORMAL_UNIT}));
        out.add(scalar("bumpStrength", lighting.bumpStrength()));
        if (variant.usesHeight()) {
            if (maps == null) throw new IllegalArgumentException("shadows, occlusion and parallax need a height field");
            out.add(scalar("depth", maps.depthInCanvasWidths()));
        }
        if (variant.parallax() || !normalsOnly) out.add(scalar("aspect", space.aspect()));
        if (variant.parallax()) {
            // without an eye the view is head-on, as from infinitely far above (a variant compiled with parallax anyway)
            double[] eye = relief.eye() != null ? space.point(relief.eye().x(), relief.eye().y(), relief.eye().z()) : space.point(0.5, 0.5, HEAD_ON);
            out.add(new Value("eyePos", Kind.VEC3, new float[] {(float) eye[0], (float) eye[1], (float) eye[2]}));
            out.add(new Value("texels", Kind.VEC2, new float[] {maps.heights().width(), maps.heights().height()}));
        }
        if (normalsOnly) return out;
        if (variant.usesHorizons()) {
            out.add(new Value("horizonLow", Kind.INT, new float[] {HORIZON_LOW_UNIT}));
            out.add(new Value("horizonHigh", Kind.INT, new float[] {HORIZON_HIGH_UNIT}));
        }
        if (variant.shadows()) out.add(scalar("lightSize", relief.lightSize()));
        lights(lighting, space, out);
        out.add(scalar("ambient", lighting.ambient()));
        out.add(scalar("attenuationRadius", lighting.attenuationRadius()));
        RenderMode m = lighting.mode();
        switch (variant.mode()) {
            case SPECULAR_ENHANCEMENT -> {
                viewer(variant, lighting, relief, space, out);
                out.add(scalar("seDiffuse", m.seDiffuse()));
                out.add(scalar("seSpecular", m.seSpecular()));
                out.add(scalar("seExponent", m.seExponent()));
                return out;   // the grey diffuse and the mode's own highlight replace the material's
            }
            case DIFFUSE_GAIN -> {
                out.add(scalar("diffuse", lighting.diffuse()));
                out.add(scalar("gain", m.gain()));
                return out;   // diffuse only
            }
            case UNSHARP -> {
                out.add(scalar("unsharpGain", m.unsharpGain()));
                // one step of the unsharp blur in texture coordinates: the radius in texels of this canvas
                out.add(new Value("unsharpStep", Kind.VEC2, new float[] {(float) m.unsharpRadius() / space.width(), (float) m.unsharpRadius() / space.height()}));
            }
            default -> { }
        }
        viewer(variant, lighting, relief, space, out);
        material(variant.shading(), lighting, out);
        if (variant.varnish()) {
            Varnish coat = lighting.varnish();
            out.add(scalar("varnish", coat.gloss()));
            out.add(scalar("varnishRoughness", coat.roughness()));
            out.add(new Value("varnishStep", Kind.VEC2, new float[] {(float) coat.blurTexels() / space.width(), (float) coat.blurTexels() / space.height()}));
        }
        return out;
    }

    private static void lights(Lighting lighting, CanvasSpace space, List<Value> out) {
        List<Light> lights = lighting.shadedLights();
        int count = lights.size();
        // arrays as long as the lights: the shaders are compiled with LIGHT_SLOTS = the light count
        float[] pos = new float[3 * count];
        float[] col = new float[3 * count];
        float[] infinity = new float[3 * count];   // x = 1: lightPos holds a direction (vec3 so it rides the vec3-array path)
        for (int i = 0; i < count; i++) {
            Light l = lights.get(i);
            double[] p = space.light(l);
            for (int k = 0; k < 3; k++) pos[3 * i + k] = (float) p[k];
            col[3 * i] = (float) l.red();
            col[3 * i + 1] = (float) l.green();
            col[3 * i + 2] = (float) l.blue();
            infinity[3 * i] = l.directional() ? 1 : 0;
        }
        out.add(new Value("lightCount", Kind.INT, new float[] {count}));
        out.add(new Value("lightPos", Kind.VEC3_ARRAY, pos));
        out.add(new Value("lightColour", Kind.VEC3_ARRAY, col));
        out.add(new Value("lightAtInfinity", Kind.VEC3_ARRAY, infinity));
    }

    /**
     * The viewer, for the highlights (diffuse gain has none, so its program drops the viewer). With a parallax eye the
     * highlights are seen from that eye too: the eye that sees the relief shifted is the one the light reflects into,
     * as in the CPU reference, so a head-coupled view moves both together. Head-on, the lighting's own viewer.
     */
    private static void viewer(ShaderVariant variant, Lighting lighting, Relief relief, CanvasSpace space, List<Value> out) {
        Relief.Eye eye = variant.parallax() ? relief.eye() : null;
        double[] v = eye != null ? space.point(eye.x(), eye.y(), eye.z()) : space.viewer(lighting);
        out.add(new Value("viewerPos", Kind.VEC3, new float[] {(float) v[0], (float) v[1], (float) v[2]}));
    }

    /** The material of default shading: k_d, k_s and the model's specular parameters. */
    private static void material(Shading shading, Lighting lighting, List<Value> out) {
        out.add(scalar("diffuse", lighting.diffuse()));
        out.add(scalar("specular", lighting.specular()));
        if (shading == Shading.COOK_TORRANCE) {
            out.add(scalar("roughness", lighting.roughness()));
            out.add(scalar("f0", lighting.f0()));
        } else {
            out.add(scalar("shininess", lighting.shininess()));
        }
    }

    private static Value scalar(String name, double v) { return new Value(name, Kind.FLOAT, new float[] {(float) v}); }
}
