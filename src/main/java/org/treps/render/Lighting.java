package org.treps.render;

import java.util.List;

/**
 * Everything the shading equations read besides the two textures. Positions are in canvas units
 * (see {@link Light}); the viewer is a point like a light. Immutable; the "with" methods return copies.
 *
 * @param lights          1 to {@link #MAX_LIGHTS} point lights; Gouraud uses only the first
 * @param ambient         k_a, times the colour texture
 * @param diffuse         k_d
 * @param specular        k_s
 * @param shininess       the Phong/Blinn exponent q (> 0)
 * @param attenuationRadius distance (canvas widths) at which a light fades to nothing; 0 = no attenuation
 * @param viewerX         viewer position, canvas units like a light
 * @param roughness       Cook-Torrance m, the rms microfacet slope (> 0)
 * @param f0              Cook-Torrance Fresnel reflectance at normal incidence (0..1)
 * @param bumpStrength    scales the normals' x,y before renormalising: 0 flattens, 1 keeps, >1 exaggerates
 * @param mode            the inspection mode ({@link RenderMode}; default shading unless set)
 * @param varnish         the clear coat ({@link Varnish#NONE} unless set)
 * @param linearLight     shade in linear light: the colour texel is decoded from sRGB, lit, and the sum encoded back
 *                        (a capture's albedo, whose photos are sRGB of albedo times shading); off for painted colour,
 *                        whose look every golden image was made with
 */
public record Lighting(List<Light> lights, double ambient, double diffuse, double specular, double shininess,
                       double attenuationRadius, double viewerX, double viewerY, double viewerZ,
                       double roughness, double f0, double bumpStrength, RenderMode mode, Varnish varnish,
                       boolean linearLight) {
    /** The shaders hold uniform arrays of this length. */
    public static final int MAX_LIGHTS = 4;

    public Lighting {
        lights = List.copyOf(lights);
        if (lights.isEmpty() || lights.size() > MAX_LIGHTS)
            throw new IllegalArgumentException("need 1 to " + MAX_LIGHTS + " lights, got " + lights.size());
        if (!(ambient >= 0 && diffuse >= 0 && specular >= 0))
            throw new IllegalArgumentException("ambient, diffuse and specular must not be negative");
        if (!(shininess > 0)) throw new IllegalArgumentException("shininess must be positive, was " + shininess);
        if (!(attenuationRadius >= 0)) throw new IllegalArgumentException("attenuation radius must not be negative");
        if (!(roughness > 0)) throw new IllegalArgumentException("roughness must be positive, was " + roughness);
        if (!(f0 >= 0 && f0 <= 1)) throw new IllegalArgumentException("F0 must lie in 0..1, was " + f0);
        if (!(bumpStrength >= 0)) throw new IllegalArgumentException("bump strength must not be negative");
        if (!(viewerZ > 0)) throw new IllegalArgumentException("the viewer must be in front of the canvas (z > 0), was " + viewerZ);
        if (mode == null) mode = RenderMode.DEFAULT;
        if (varnish == null) varnish = Varnish.NONE;
    }

    /** Shading on the colour as stored (no linear light). */
    public Lighting(List<Light> lights, double ambient, double diffuse, double specular, double shininess,
                    double attenuationRadius, double viewerX, double viewerY, double viewerZ,
                    double roughness, double f0, double bumpStrength, RenderMode mode, Varnish varnish) {
        this(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, varnish, false);
    }

    public Lighting withLinearLight(boolean on) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, varnish, on);
    }

    /** No varnish. */
    public Lighting(List<Light> lights, double ambient, double diffuse, double specular, double shininess,
                    double attenuationRadius, double viewerX, double viewerY, double viewerZ,
                    double roughness, double f0, double bumpStrength, RenderMode mode) {
        this(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, Varnish.NONE);
    }

    public Lighting withVarnish(Varnish v) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, v, linearLight);
    }

    /** Default shading (no inspection mode). */
    public Lighting(List<Light> lights, double ambient, double diffuse, double specular, double shininess,
                    double attenuationRadius, double viewerX, double viewerY, double viewerZ,
                    double roughness, double f0, double bumpStrength) {
        this(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, RenderMode.DEFAULT);
    }

    public Lighting withMode(RenderMode m) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, m, varnish, linearLight);
    }

    /** The lights the equations use, after the mode's preset (raking) if any. */
    public List<Light> shadedLights() { return mode.effectiveLights(lights); }

    /** One white light above the top-left quarter, a viewer two canvas widths in front of the centre. */
    public static Lighting defaults() {
        return new Lighting(List.of(Light.white(0.3, 0.3, 0.6)), 0.15, 0.85, 0.5, 32, 0,
                0.5, 0.5, 2.0, 0.3, 0.2, 1.0);
    }

    public Light light() { return lights.get(0); }

    public Lighting withLights(List<Light> l) {
        return new Lighting(l, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, varnish, linearLight);
    }

    public Lighting withLight(Light l) { return withLights(List.of(l)); }

    /** Replaces the first light, keeping the others. */
    public Lighting withFirstLight(Light l) {
        var copy = new java.util.ArrayList<>(lights);
        copy.set(0, l);
        return withLights(copy);
    }

    public Lighting withMaterial(double ka, double kd, double ks, double q) {
        return new Lighting(lights, ka, kd, ks, q, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, varnish, linearLight);
    }

    public Lighting withSpecular(double ks) { return withMaterial(ambient, diffuse, ks, shininess); }

    public Lighting withShininess(double q) { return withMaterial(ambient, diffuse, specular, q); }

    public Lighting withAttenuationRadius(double r) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, r, viewerX, viewerY, viewerZ, roughness, f0, bumpStrength, mode, varnish, linearLight);
    }

    public Lighting withViewer(double x, double y, double z) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, x, y, z, roughness, f0, bumpStrength, mode, varnish, linearLight);
    }

    public Lighting withMicrofacets(double m, double fresnel0) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, m, fresnel0, bumpStrength, mode, varnish, linearLight);
    }

    public Lighting withBumpStrength(double s) {
        return new Lighting(lights, ambient, diffuse, specular, shininess, attenuationRadius, viewerX, viewerY, viewerZ, roughness, f0, s, mode, varnish, linearLight);
    }
}
