package org.treps.render;

/**
 * A clear coat over the paint: a second, sharper specular lobe (Beckmann microfacets of its own roughness,
 * Schlick's Fresnel for a dielectric of index 1.5, F0 = 0.04) on a blurred normal map, because varnish
 * levels the brush marks and follows the smoothed surface, not every ridge. Only the lit shaders (Phong,
 * Blinn-Phong, Cook-Torrance) and their CPU reference draw it; flat and Gouraud ignore it.
 *
 * @param gloss     0 = no varnish (the default), 1 = a freshly varnished painting
 * @param roughness the coat's Beckmann m (rms slope), > 0; smaller is sharper
 * @param blurTexels how far apart (texels) the 5x5 binomial blur of the normals takes its taps (a Gaussian of
 *                   sigma = that spacing): the brush marks the varnish levels
 */
public record Varnish(double gloss, double roughness, int blurTexels) {
    /** Fresnel reflectance at normal incidence of a dielectric of index 1.5: ((1.5 - 1) / (1.5 + 1))^2. */
    public static final double F0 = 0.04;
    public static final double DEFAULT_ROUGHNESS = 0.06;
    public static final int DEFAULT_BLUR_TEXELS = 2;
    public static final Varnish NONE = new Varnish(0, DEFAULT_ROUGHNESS, DEFAULT_BLUR_TEXELS);

    public Varnish {
        if (!(gloss >= 0 && gloss <= 1)) throw new IllegalArgumentException("varnish gloss must lie in 0..1, was " + gloss);
        if (!(roughness > 0 && roughness <= 1)) throw new IllegalArgumentException("varnish roughness must lie in (0, 1], was " + roughness);
        if (blurTexels < 0 || blurTexels > 64) throw new IllegalArgumentException("varnish blur must lie in 0..64 texels, was " + blurTexels);
    }

    public Varnish withGloss(double g) { return new Varnish(g, roughness, blurTexels); }

    public Varnish withRoughness(double m) { return new Varnish(gloss, m, blurTexels); }

    /**
     * The coat's highlight for unit normal {@code n} (the blurred one), light {@code l} and viewer {@code v}:
     * {@code D F G / (4 (n.v)(n.l))} weighted by n.l, with D normalised (1/pi) so the lobe conserves energy.
     */
    public static double lobe(double[] n, double[] l, double[] v, double roughness) {
        double nl = dot(n, l);
        if (nl <= 0) return 0;
        double hx = l[0] + v[0], hy = l[1] + v[1], hz = l[2] + v[2];
        double len = Math.sqrt(hx * hx + hy * hy + hz * hz);
        double[] h = {hx / len, hy / len, hz / len};
        double nh = Math.max(dot(n, h), 1e-4), nv = Math.max(dot(n, v), 1e-4), vh = Math.max(dot(v, h), 1e-4);
        double m2 = roughness * roughness, c2 = nh * nh;
        double beckmann = Math.exp(-(1 - c2) / (c2 * m2)) / (Math.PI * m2 * c2 * c2);
        double fresnel = F0 + (1 - F0) * Math.pow(1 - vh, 5);
        double geometric = Math.min(1, Math.min(2 * nh * nv / vh, 2 * nh * nl / vh));
        return beckmann * fresnel * geometric / (4 * nv);
    }

    private static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}
