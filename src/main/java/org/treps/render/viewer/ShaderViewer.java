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
import org.treps.render.ShaderVariant;
import org.treps.render.Uniforms;

/**
 * Flat, Phong, Blinn-Phong and Cook-Torrance in Java 3D: a ShaderAppearance running the shaders/ files. Each
 * {@link ShaderVariant} the viewer meets (inspection mode, relief switches, varnish, the tracked eye's parallax) gets
 * its own program and appearance, built when first needed and kept, and the canvas quad swaps appearances when the
 * variant changes: llvmpipe would pay for every feature on every fragment if they were switched by uniforms.
 */
final class ShaderViewer extends CanvasViewer {
    private final Shading shading;
    /** A variant's appearance and its live uniforms by name. */
    private record Program(ShaderAppearance appearance, Map<String, ShaderAttributeObject> attributes) {}
    private final Map<ShaderVariant, Program> programs = new HashMap<>();
    private ShaderVariant shown;
    private int lightSlots;

    ShaderViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, ReliefMaps relief, Relief initialRelief,
                 Lighting lighting, Shading shading) {
        super(canvas, colour, normals, relief, initialRelief, lighting);
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader");
        this.shading = shading;
    }

    @Override public Shading shading() { return shading; }

    /** The variant drawn now (tests and the performance notes read it). */
    synchronized ShaderVariant variant() { return shown; }

    @Override protected Appearance createAppearance(Lighting initial) {
        lightSlots = initial.lights().size();
        shown = variant(initial);
        Program first = program(shown, initial);
        TextureUnitState colourUnit = textureUnit(() -> CanvasTextures3D.colour(colour()), null, TextureUnits.Reads.COLOUR, null);
        if (shading == Shading.FLAT) {
            first.appearance().setTextureUnitState(new TextureUnitState[] {colourUnit});
        } else if (!relieved()) {
            first.appearance().setTextureUnitState(new TextureUnitState[] {colourUnit, textureUnit(() -> CanvasTextures3D.normals(normals(), 1.0), null,
                    TextureUnits.Reads.NORMALS, (t, step) -> CanvasTextures3D.refillNormals(t, normals(), 1.0, step))});
        } else {
            // the relief's units stay bound whatever the variant: a texture no program samples costs nothing
            int w = colour().width(), h = colour().height();
            first.appearance().setTextureUnitState(new TextureUnitState[] {colourUnit,
                    textureUnit(() -> CanvasTextures3D.normalsWithHeight(reliefMaps, normals()), null, TextureUnits.Reads.NORMALS, null),
                    textureUnit(() -> CanvasTextures3D.colour(new RgbaImage(w, h, reliefMaps.horizons().lowAzimuths())), null, TextureUnits.Reads.FIXED, null),
                    textureUnit(() -> CanvasTextures3D.colour(new RgbaImage(w, h, reliefMaps.horizons().highAzimuths())), null, TextureUnits.Reads.FIXED, null)});
        }
        return first.appearance();
    }

    /** A program and appearance (without textures; {@link #replaceAppearance} brings the live ones) for {@code v}. */
    private Program program(ShaderVariant v, Lighting l) {
        Program known = programs.get(v);
        if (known != null) return known;
        GLSLShaderProgram program = new GLSLShaderProgram();
        program.setShaders(new Shader[] {
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX, ShaderSource.vertex()),
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_FRAGMENT, v.fragmentSource()),
        });
        List<Uniforms.Value> values = uniforms(v, l);
        program.setShaderAttrNames(values.stream().map(Uniforms.Value::name).toArray(String[]::new));
        ShaderAttributeSet set = new ShaderAttributeSet();
        Map<String, ShaderAttributeObject> attributes = new HashMap<>();
        for (Uniforms.Value u : values) {
            ShaderAttributeObject attribute = isArray(u)
                    ? new ShaderAttributeArray(u.name(), vectors(u.values())) : new ShaderAttributeValue(u.name(), scalar(u));
            attribute.setCapability(ShaderAttributeObject.ALLOW_VALUE_WRITE);
            set.put(attribute);
            attributes.put(u.name(), attribute);
        }
        ShaderAppearance appearance = new ShaderAppearance();
        appearance.setShaderProgram(program);
        appearance.setShaderAttributeSet(set);
        PolygonAttributes twoSided = new PolygonAttributes();
        twoSided.setCullFace(PolygonAttributes.CULL_NONE);
        appearance.setPolygonAttributes(twoSided);
        Program made = new Program(appearance, attributes);
        programs.put(v, made);
        return made;
    }

    /**
     * The variant for {@code l} and the relief now: flat has no lights; the lit models keep the light count they were
     * built with (see ShaderSource), and compile in the relief features that are on (the tracked eye's parallax too).
     */
    private ShaderVariant variant(Lighting l) {
        return ShaderVariant.of(shading, l, relieved() ? relief() : Relief.NONE);
    }

    private boolean relieved() { return reliefMaps != null && shading != Shading.FLAT; }

    private List<Uniforms.Value> uniforms(ShaderVariant v, Lighting l) {
        return Uniforms.of(v, l, space, relieved() ? relief() : Relief.NONE, reliefMaps);
    }

    @Override protected List<Uniforms.Value> uniformsNow() {
        Lighting l = lighting();
        return uniforms(variant(l), l);
    }

    @Override protected synchronized void applyLighting(Lighting l) {
        if (shading != Shading.FLAT && l.lights().size() != lightSlots)
            throw new IllegalArgumentException("this viewer was built for " + lightSlots + " light(s); got " + l.lights().size()
                    + " (build a new viewer to change the number of lights)");
        ShaderVariant v = variant(l);
        Program p = program(v, l);
        for (Uniforms.Value u : uniforms(v, l)) {
            ShaderAttributeObject attribute = p.attributes().get(u.name());
            if (attribute == null || u.kind() == Uniforms.Kind.INT && (u.name().endsWith("Map") || u.name().startsWith("horizon")))
                continue;   // samplers never change
            attribute.setValue(isArray(u) ? vectors(u.values()) : scalar(u));
        }
        if (!v.equals(shown)) {
            replaceAppearance(p.appearance());
            shown = v;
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
