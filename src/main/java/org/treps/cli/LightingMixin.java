package org.treps.cli;

import java.util.ArrayList;
import java.util.List;
import org.treps.model.BadInputException;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.Varnish;
import picocli.CommandLine.Option;

/** The shading and light options that render, view and kiosk share. */
final class LightingMixin {
    @Option(names = "--shader", paramLabel = "MODEL", defaultValue = "phong",
            description = "flat, gouraud, phong, blinn-phong or cook-torrance (default: ${DEFAULT-VALUE}).")
    String shader;

    @Option(names = "--light", paramLabel = "X,Y,Z",
            description = "Light position: x,y across the canvas 0..1 from the top-left (y down), z height in canvas widths. Repeat for up to 4 lights.")
    List<String> lights = new ArrayList<>();

    @Option(names = "--light-dir", paramLabel = "X,Y,Z",
            description = "A directional light (at infinity, no attenuation): the direction towards it, x to the canvas right, "
                    + "y to the canvas TOP, z out of the canvas; normalised. Counts with --light towards the 4 lights.")
    List<String> directions = new ArrayList<>();

    @Option(names = "--mode", paramLabel = "MODE", defaultValue = "default",
            description = "Inspection mode: default, normals, specular-enhancement, diffuse-gain, raking or unsharp (default: ${DEFAULT-VALUE}).")
    String mode;

    @Option(names = "--se-diffuse", paramLabel = "KD", description = "specular-enhancement: weight of the grey diffuse term (default 0.3).")
    Double seDiffuse;

    @Option(names = "--se-specular", paramLabel = "KS", description = "specular-enhancement: weight of the highlight (default 0.8).")
    Double seSpecular;

    @Option(names = "--se-exponent", paramLabel = "N", description = "specular-enhancement: highlight exponent, larger is narrower (default 60).")
    Double seExponent;

    @Option(names = "--gain", paramLabel = "G", description = "diffuse-gain: how much faster n.l falls from its peak (default 4).")
    Double gain;

    @Option(names = "--raking-elevation", paramLabel = "DEG", description = "raking: light elevation above the canvas (default 10).")
    Double rakingElevation;

    @Option(names = "--raking-azimuth", paramLabel = "DEG", description = "raking: light azimuth anticlockwise from the canvas right; 180 = from the left (default 180).")
    Double rakingAzimuth;

    @Option(names = "--unsharp-gain", paramLabel = "G", description = "unsharp: weight of the normals' high-pass (default 2).")
    Double unsharpGain;

    @Option(names = "--unsharp-radius", paramLabel = "TEXELS", description = "unsharp: blur reach, 1 to 8 texels (default 2).")
    Integer unsharpRadius;

    @Option(names = "--light-colour", paramLabel = "#RRGGBB",
            description = "Light colour (#RRGGBB, white or warm); the i-th goes with the i-th --light.")
    List<String> colours = new ArrayList<>();

    @Option(names = "--ambient", paramLabel = "KA", description = "Ambient coefficient (default 0.15).")
    Double ambient;

    @Option(names = "--diffuse", paramLabel = "KD", description = "Diffuse coefficient (default 0.85).")
    Double diffuse;

    @Option(names = "--specular", paramLabel = "KS", description = "Specular coefficient (default 0.5).")
    Double specular;

    @Option(names = "--shininess", paramLabel = "Q", description = "Phong/Blinn exponent (default 32).")
    Double shininess;

    @Option(names = "--bump", paramLabel = "S", description = "Bump strength: 0 flat, 1 as built, more exaggerates (default 1).")
    Double bump;

    @Option(names = "--roughness", paramLabel = "M", description = "Cook-Torrance microfacet slope m (default 0.3).")
    Double roughness;

    @Option(names = "--f0", paramLabel = "F0", description = "Cook-Torrance Fresnel reflectance at normal incidence (default 0.2).")
    Double f0;

    @Option(names = "--varnish", paramLabel = "GLOSS",
            description = "Clear coat over the paint: a sharp Fresnel highlight (F0 0.04) on the smoothed surface; 0 none, 1 freshly varnished (default 0). Lit shaders only.")
    Double varnish;

    @Option(names = "--varnish-roughness", paramLabel = "R", description = "The coat's microfacet slope, smaller is sharper (default " + Varnish.DEFAULT_ROUGHNESS + ").")
    Double varnishRoughness;

    Shading shading() { return Shading.parse(shader); }

    RenderMode renderMode() {
        RenderMode m = RenderMode.DEFAULT.withKind(RenderMode.Kind.parse(mode));
        m = m.withSpecularEnhancement(seDiffuse == null ? m.seDiffuse() : seDiffuse, seSpecular == null ? m.seSpecular() : seSpecular,
                seExponent == null ? m.seExponent() : seExponent);
        if (gain != null) m = m.withGain(gain);
        m = m.withRaking(rakingElevation == null ? m.rakingElevation() : rakingElevation, rakingAzimuth == null ? m.rakingAzimuth() : rakingAzimuth);
        return m.withUnsharp(unsharpGain == null ? m.unsharpGain() : unsharpGain, unsharpRadius == null ? m.unsharpRadius() : unsharpRadius);
    }

    Lighting lighting() {
        Lighting l = Lighting.defaults();
        try {
            l = l.withLights(LightOptions.lights(lights, directions, colours, l.light())).withMode(renderMode());
            if (ambient != null || diffuse != null)
                l = l.withMaterial(ambient == null ? l.ambient() : ambient, diffuse == null ? l.diffuse() : diffuse, l.specular(), l.shininess());
            if (specular != null) l = l.withSpecular(specular);
            if (shininess != null) l = l.withShininess(shininess);
            if (bump != null) l = l.withBumpStrength(bump);
            if (roughness != null || f0 != null)
                l = l.withMicrofacets(roughness == null ? l.roughness() : roughness, f0 == null ? l.f0() : f0);
            if (varnish != null || varnishRoughness != null)
                l = l.withVarnish(new Varnish(varnish == null ? 0 : varnish,
                        varnishRoughness == null ? Varnish.DEFAULT_ROUGHNESS : varnishRoughness, Varnish.DEFAULT_BLUR_TEXELS));
        } catch (IllegalArgumentException e) {
            throw new BadInputException(e.getMessage());
        }
        return l;
    }
}
