package org.treps.render;

import java.util.Arrays;
import java.util.stream.Collectors;
import org.treps.model.BadInputException;

/** The shading models every host (CPU reference, OSMesa, Java 3D) implements with the same equations. */
public enum Shading {
    /** The colour texture, unlit. */
    FLAT("flat", "flat"),
    /** The seed's light map: colour x DOT3(normal, light vector), fixed-function texture combiners. */
    GOURAUD("gouraud", null),
    /** Ambient + diffuse + reflect-vector specular per pixel. */
    PHONG("phong", "phong"),
    /** Phong with the half vector in place of the reflected ray. */
    BLINN_PHONG("blinn-phong", "blinn_phong"),
    /** Microfacet specular: Beckmann roughness, Schlick Fresnel, geometric attenuation. */
    COOK_TORRANCE("cook-torrance", "cook_torrance");

    private final String cliName;
    private final String shaderName;

    Shading(String cliName, String shaderName) {
        this.cliName = cliName;
        this.shaderName = shaderName;
    }

    /** The name used on the command line and in docs. */
    public String cliName() { return cliName; }

    /** Base name of the fragment shader under /shaders, or null for the fixed-function Gouraud path. */
    public String shaderName() { return shaderName; }

    public boolean usesShader() { return shaderName != null; }

    /** @throws BadInputException naming the accepted values when {@code name} is not one of them */
    public static Shading parse(String name) {
        for (Shading s : values())
            if (s.cliName.equalsIgnoreCase(name) || s.name().equalsIgnoreCase(name)) return s;
        throw new BadInputException("unknown shader '" + name + "'; use one of " + names());
    }

    public static String names() {
        return Arrays.stream(values()).map(Shading::cliName).collect(Collectors.joining(", "));
    }

    @Override public String toString() { return cliName; }
}
