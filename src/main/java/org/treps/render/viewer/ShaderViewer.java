package org.treps.render.viewer;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.jogamp.java3d.Appearance;
import org.jogamp.java3d.Canvas3D;
import org.jogamp.java3d.GLSLShaderProgram;
import org.jogamp.java3d.PolygonAttributes;
import org.jogamp.java3d.Shader;
import org.jogamp.java3d.ShaderAppearance;
import org.jogamp.java3d.ShaderAttributeArray;
import org.jogamp.java3d.ShaderAttributeObject;
import org.jogamp.java3d.ShaderAttributeSet;
import org.jogamp.java3d.ShaderAttributeValue;
import org.jogamp.java3d.SourceCodeShader;
import org.jogamp.java3d.TextureUnitState;
import org.jogamp.vecmath.Vector3f;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.render.ShaderSource;
import org.treps.render.Uniforms;

/** Flat, Phong, Blinn-Phong and Cook-Torrance in Java 3D: a ShaderAppearance running the shaders/ files. */
final class ShaderViewer extends CanvasViewer {
    private final Shading shading;
    private final Map<String, ShaderAttributeObject> attributes = new HashMap<>();
    private int lightSlots;
    private ShaderAppearance shaderAppearance;
    private String[] attributeNames;
    /** The switches the running program was compiled with; a lighting that needs others gets a new program. */
    private List<String> compiledDefines;

    ShaderViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, ReliefMaps relief, Relief initialRelief,
                 Lighting lighting, Shading shading) {
        super(canvas, colour, normals, relief, initialRelief, lighting);
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader");
        this.shading = shading;
    }

    @Override public Shading shading() { return shading; }

    @Override protected Appearance createAppearance(Lighting initial) {
        lightSlots = initial.lights().size();
        List<Uniforms.Value> values = uniforms(initial);
        attributeNames = values.stream().map(Uniforms.Value::name).toArray(String[]::new);
        compiledDefines = defines(initial);
        ShaderAttributeSet set = new ShaderAttributeSet();
        for (Uniforms.Value v : values) {
            ShaderAttributeObject attribute = isArray(v)
                    ? new ShaderAttributeArray(v.name(), vectors(v.values())) : new ShaderAttributeValue(v.name(), scalar(v));
            attribute.setCapability(ShaderAttributeObject.ALLOW_VALUE_WRITE);
            set.put(attribute);
            attributes.put(v.name(), attribute);
        }
        ShaderAppearance appearance = new ShaderAppearance();
        appearance.setCapability(ShaderAppearance.ALLOW_SHADER_PROGRAM_WRITE);
        appearance.setShaderProgram(program(compiledDefines));
        appearance.setShaderAttributeSet(set);
        shaderAppearance = appearance;
        TextureUnitState colourUnit = textureUnit(() -> CanvasTextures3D.colour(colour), null);
        if (shading == Shading.FLAT) {
            appearance.setTextureUnitState(new TextureUnitState[] {colourUnit});
        } else if (!relieved()) {
            appearance.setTextureUnitState(new TextureUnitState[] {colourUnit, textureUnit(() -> CanvasTextures3D.normals(normals, 1.0), null)});
        } else {
            int w = colour.width(), h = colour.height();
            appearance.setTextureUnitState(new TextureUnitState[] {colourUnit,
                    textureUnit(() -> CanvasTextures3D.normalsWithHeight(reliefMaps, normals), null),
                    textureUnit(() -> CanvasTextures3D.colour(new RgbaImage(w, h, reliefMaps.horizons().lowAzimuths())), null),
                    textureUnit(() -> CanvasTextures3D.colour(new RgbaImage(w, h, reliefMaps.horizons().highAzimuths())), null)});
        }
        PolygonAttributes twoSided = new PolygonAttributes();
        twoSided.setCullFace(PolygonAttributes.CULL_NONE);
        appearance.setPolygonAttributes(twoSided);
        return appearance;
    }

    /**
     * Flat has no lights; the lit models are compiled for the initial number of lights (see ShaderSource) and, with a
     * height field, with every relief switch: the keys and menus turn shadows and occlusion off by uniform
     * ({@link Uniforms}' strengths), and parallax follows the viewer's eye.
     */
    private GLSLShaderProgram program(List<String> defines) {
        String fragment = shading == Shading.FLAT ? ShaderSource.read("flat.frag") : ShaderSource.fragment(shading, lightSlots, defines);
        GLSLShaderProgram program = new GLSLShaderProgram();
        program.setShaders(new Shader[] {
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX, ShaderSource.vertex()),
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_FRAGMENT, fragment),
        });
        program.setShaderAttrNames(attributeNames);
        return program;
    }

    /**
     * The compile-time switches {@code l} needs. The varnish coat is compiled in only while it shows (gloss above 0):
     * llvmpipe runs both sides of a branch, and the coat's 25 taps doubled a frame's cost even at gloss 0.
     */
    private List<String> defines(Lighting l) {
        if (shading == Shading.FLAT) return List.of();
        List<String> defines = new java.util.ArrayList<>(relieved() ? List.of("SHADOWS", "OCCLUSION", "PARALLAX") : List.of());
        if (l.varnish().gloss() > 0) defines.add("VARNISH");
        return List.copyOf(defines);
    }

    /**
     * Swaps in a program compiled for {@code l}'s switches when they differ from the running one's (a coat put on a
     * bare canvas, or taken off); the uniforms stay, as both programs declare the same names.
     */
    private void useProgramFor(Lighting l) {
        List<String> wanted = defines(l);
        if (shaderAppearance == null || wanted.equals(compiledDefines)) return;
        compiledDefines = wanted;
        shaderAppearance.setShaderProgram(program(wanted));
    }

    /** The switches of the program now running (tests). */
    List<String> compiledDefines() { return compiledDefines; }

    private boolean relieved() { return reliefMaps != null && shading != Shading.FLAT; }

    private List<Uniforms.Value> uniforms(Lighting l) {
        return relieved() ? Uniforms.of(shading, l, space, relief(), reliefMaps) : Uniforms.of(shading, l, space);
    }

    @Override protected void applyLighting(Lighting l) {
        if (shading != Shading.FLAT && l.lights().size() != lightSlots)
            throw new IllegalArgumentException("this viewer was built for " + lightSlots + " light(s); got " + l.lights().size()
                    + " (build a new viewer to change the number of lights)");
        useProgramFor(l);
        for (Uniforms.Value v : uniforms(l)) {
            ShaderAttributeObject attribute = attributes.get(v.name());
            if (attribute == null || v.name().endsWith("Map")) continue;   // samplers never change
            if (v.name().startsWith("horizon")) continue;
            attribute.setValue(isArray(v) ? vectors(v.values()) : scalar(v));
        }
    }

    /** Java 3D takes a one-element GLSL array for a plain value and refuses a ShaderAttributeArray for it. */
    private static boolean isArray(Uniforms.Value v) {
        return v.kind() == Uniforms.Kind.VEC3_ARRAY && v.values().length > 3;
    }

    private static Object scalar(Uniforms.Value v) {
        float[] f = v.values();
        return switch (v.kind()) {
            case INT -> Integer.valueOf((int) f[0]);
            case FLOAT -> Float.valueOf(f[0]);
            case VEC2 -> new org.jogamp.vecmath.Vector2f(f[0], f[1]);
            case VEC3, VEC3_ARRAY -> new Vector3f(f[0], f[1], f[2]);
        };
    }

    private static Vector3f[] vectors(float[] f) {
        Vector3f[] v = new Vector3f[f.length / 3];
        for (int i = 0; i < v.length; i++) v[i] = new Vector3f(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
        return v;
    }
}
