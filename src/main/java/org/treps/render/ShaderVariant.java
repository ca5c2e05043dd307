package org.treps.render;

import java.util.ArrayList;
import java.util.List;

/**
 * Which compiled program of a shading model draws a frame: its light slots and the compile-time switches for the
 * inspection mode, the relief features and the varnish coat (docs/decisions/shader-variants.md). llvmpipe runs both
 * sides of every branch, so a feature switched off by a uniform flag still costs its full price; each host therefore
 * compiles one program per variant it meets and swaps programs when the user changes mode, relief or coat. Equal
 * variants compile to the same program, so a record is the hosts' cache key.
 *
 * @param shading     the model; a lit one or flat (Gouraud has no shader)
 * @param lightSlots  the light loop's bound, the number of lights (lit models; 0 for flat)
 * @param mode        the inspection mode's compile-time switch, default shading and raking alike as {@code DEFAULT}
 * @param shadows     cast shadows (SHADOWS)
 * @param occlusion   ambient occlusion (OCCLUSION)
 * @param parallax    parallax occlusion mapping (PARALLAX)
 * @param varnish     the clear coat (VARNISH)
 * @param linearLight the colour decoded from sRGB before shading and the sum encoded after (LINEAR_LIGHT)
 */
public record ShaderVariant(Shading shading, int lightSlots, RenderMode.Kind mode,
                            boolean shadows, boolean occlusion, boolean parallax, boolean varnish, boolean linearLight) {
    public ShaderVariant {
        if (!shading.usesShader()) throw new IllegalArgumentException(shading + " has no shader; it runs on texture combiners");
        if (mode == RenderMode.Kind.RAKING) mode = RenderMode.Kind.DEFAULT;   // the same equations under a preset light
        if (shading == Shading.FLAT) {
            lightSlots = 0;
            mode = RenderMode.Kind.DEFAULT;
            shadows = occlusion = parallax = varnish = linearLight = false;   // decoding and encoding unlit colour is the identity
        } else if (lightSlots < 1 || lightSlots > Lighting.MAX_LIGHTS) {
            throw new IllegalArgumentException("light slots must lie in 1.." + Lighting.MAX_LIGHTS + ", was " + lightSlots);
        }
        // the normals mode shows the (parallax-shifted) normal alone: no light, so no shadow, occlusion or coat
        if (mode == RenderMode.Kind.NORMALS) shadows = occlusion = varnish = linearLight = false;
        // the inspection modes show the paint without its coat
        if (mode != RenderMode.Kind.DEFAULT) varnish = false;
    }

    /** Shading on the colour as stored. */
    public ShaderVariant(Shading shading, int lightSlots, RenderMode.Kind mode, boolean shadows, boolean occlusion, boolean parallax, boolean varnish) {
        this(shading, lightSlots, mode, shadows, occlusion, parallax, varnish, false);
    }

    /**
     * The variant that draws {@code lighting} with {@code relief}; {@code relief} must be {@link Relief#NONE}-like
     * (no height used) when the host has no height field.
     */
    public static ShaderVariant of(Shading shading, Lighting lighting, Relief relief) {
        return new ShaderVariant(shading, lighting.lights().size(), lighting.mode().kind(),
                relief.shadows(), relief.occlusion(), relief.eye() != null, lighting.varnish().gloss() > 0, lighting.linearLight());
    }

    /** Whether the program samples the height field (the normal texture's alpha): any relief switch. */
    public boolean usesHeight() { return shadows || occlusion || parallax; }

    /** Whether the program reads the horizon textures. */
    public boolean usesHorizons() { return shadows || occlusion; }

    /** The {@code #define} names after {@code LIGHT_SLOTS}, in a fixed order. */
    public List<String> defines() {
        List<String> d = new ArrayList<>();
        if (mode != RenderMode.Kind.DEFAULT) d.add("MODE_" + mode.name());
        if (shadows) d.add("SHADOWS");
        if (occlusion) d.add("OCCLUSION");
        if (parallax) d.add("PARALLAX");
        if (varnish) d.add("VARNISH");
        if (linearLight) d.add("LINEAR_LIGHT");
        return d;
    }

    /** The fragment shader's source for this variant. */
    public String fragmentSource() {
        return shading == Shading.FLAT ? ShaderSource.read("flat.frag") : ShaderSource.fragment(shading, lightSlots, defines());
    }
}
