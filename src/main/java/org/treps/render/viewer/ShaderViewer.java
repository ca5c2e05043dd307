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
import org.treps.render.Shading;
import org.treps.render.ShaderSource;
import org.treps.render.Uniforms;

/** Flat, Phong, Blinn-Phong and Cook-Torrance in Java 3D: a ShaderAppearance running the shaders/ files. */
final class ShaderViewer extends CanvasViewer {
    private final Shading shading;
    private final Map<String, ShaderAttributeObject> attributes = new HashMap<>();
    private int lightSlots;

    ShaderViewer(Canvas3D canvas, RgbaImage colour, NormalMap normals, Lighting lighting, Shading shading) {
        super(canvas, colour, normals, lighting);
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader");
        this.shading = shading;
    }

    @Override protected Appearance createAppearance(Lighting initial) {
        GLSLShaderProgram program = new GLSLShaderProgram();
        program.setShaders(new Shader[] {
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX, ShaderSource.vertex()),
                new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_FRAGMENT, fragmentSource(initial)),
        });
        List<Uniforms.Value> values = Uniforms.of(shading, initial, space);
        program.setShaderAttrNames(values.stream().map(Uniforms.Value::name).toArray(String[]::new));
        ShaderAttributeSet set = new ShaderAttributeSet();
        for (Uniforms.Value v : values) {
            ShaderAttributeObject attribute = isArray(v)
                    ? new ShaderAttributeArray(v.name(), vectors(v.values())) : new ShaderAttributeValue(v.name(), scalar(v));
            attribute.setCapability(ShaderAttributeObject.ALLOW_VALUE_WRITE);
            set.put(attribute);
            attributes.put(v.name(), attribute);
        }
        ShaderAppearance appearance = new ShaderAppearance();
        appearance.setShaderProgram(program);
        appearance.setShaderAttributeSet(set);
        TextureUnitState colourUnit = textureUnit(() -> CanvasTextures3D.colour(colour), null);
        appearance.setTextureUnitState(shading == Shading.FLAT ? new TextureUnitState[] {colourUnit}
                : new TextureUnitState[] {colourUnit, textureUnit(() -> CanvasTextures3D.normals(normals, 1.0), null)});
        PolygonAttributes twoSided = new PolygonAttributes();
        twoSided.setCullFace(PolygonAttributes.CULL_NONE);
        appearance.setPolygonAttributes(twoSided);
        return appearance;
    }

    /** Flat has no lights; the lit models are compiled for the initial number of lights (see ShaderSource). */
    private String fragmentSource(Lighting initial) {
        lightSlots = initial.lights().size();
        return shading == Shading.FLAT ? ShaderSource.read("flat.frag") : ShaderSource.fragment(shading, lightSlots);
    }

    @Override protected void applyLighting(Lighting l) {
        if (shading != Shading.FLAT && l.lights().size() != lightSlots)
            throw new IllegalArgumentException("this viewer was built for " + lightSlots + " light(s); got " + l.lights().size()
                    + " (build a new viewer to change the number of lights)");
        for (Uniforms.Value v : Uniforms.of(shading, l, space)) {
            ShaderAttributeObject attribute = attributes.get(v.name());
            if (attribute == null || v.name().endsWith("Map")) continue;   // samplers never change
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
            case VEC3, VEC3_ARRAY -> new Vector3f(f[0], f[1], f[2]);
        };
    }

    private static Vector3f[] vectors(float[] f) {
        Vector3f[] v = new Vector3f[f.length / 3];
        for (int i = 0; i < v.length; i++) v[i] = new Vector3f(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
        return v;
    }
}
