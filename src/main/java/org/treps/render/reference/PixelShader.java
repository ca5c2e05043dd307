package org.treps.render.reference;

import org.treps.compose.colour.Srgb;
import org.treps.render.CanvasSpace;
import org.treps.render.Light;
import org.treps.render.Lighting;
import org.treps.render.RenderMode;
import org.treps.render.Shading;
import org.treps.render.Varnish;

/**
 * One pixel of the flat, Phong, Blinn-Phong and Cook-Torrance fragment shaders, line for line; the relief's
 * shadow, occlusion and raised point come in from {@link ReliefTracer}.
 */
final class PixelShader {
    private final Shading shading;
    private final Lighting lighting;
    private final CanvasSpace space;
    private final java.util.List<Light> lights;
    private final double[][] lightPositions;
    private final double[] viewer;
    private final RenderMode mode;
    private final boolean linearLight;

    PixelShader(Shading shading, Lighting lighting, CanvasSpace space) {
        this.shading = shading;
        this.lighting = lighting;
        this.space = space;
        this.lights = lighting.shadedLights();
        this.lightPositions = lights.stream().map(space::light).toArray(double[][]::new);
        this.mode = lighting.mode();
        this.viewer = space.viewer(lighting);
        // as render.ShaderVariant: flat colour and the normals mode are unlit, so they stay as stored
        this.linearLight = lighting.linearLight() && shading != Shading.FLAT && mode.kind() != RenderMode.Kind.NORMALS;
    }

    /** @param u,v the texel centre, 0..1 from the top-left */
    int shade(int argb, byte[] normals, int at, double u, double v) {
        return shade(argb, normals, at, u, v, 0, 1, null);
    }

    /**
     * As above for a surface point {@code z} canvas widths above the plane, with the ambient term scaled by
     * {@code open} (ambient occlusion, 1 = open) and light i by {@code visible[i]} (its unshadowed fraction; null: all 1).
     */
    int shade(int argb, byte[] normals, int at, double u, double v, double z, double open, double[] visible) {
        double br = ReferenceRenderer.channel(argb, 16), bg = ReferenceRenderer.channel(argb, 8), bb = ReferenceRenderer.channel(argb, 0);
        if (shading == Shading.FLAT) return ReferenceRenderer.pack(br, bg, bb);

        double[] p = space.point(u, v, z);
        double[] e = Modes.encodedNormal(mode, normals, at, space.width(), space.height());
        double[] n = normalize((e[0] * 2 - 1) * lighting.bumpStrength(), (e[1] * 2 - 1) * lighting.bumpStrength(), e[2] * 2 - 1);
        if (mode.kind() == RenderMode.Kind.NORMALS) return ReferenceRenderer.pack((n[0] + 1) * 0.5, (n[1] + 1) * 0.5, (n[2] + 1) * 0.5);
        if (linearLight) { br = Srgb.linear(argb >> 16 & 0xff); bg = Srgb.linear(argb >> 8 & 0xff); bb = Srgb.linear(argb & 0xff); }
        if (mode.kind() == RenderMode.Kind.SPECULAR_ENHANCEMENT) { br = RenderMode.SE_GREY; bg = RenderMode.SE_GREY; bb = RenderMode.SE_GREY; }
        double[] view = normalize(viewer[0] - p[0], viewer[1] - p[1], viewer[2] - p[2]);
        double ka = lighting.ambient() * open;
        Varnish coat = lighting.varnish();
        boolean varnished = coat.gloss() > 0 && mode.kind().defaultShading();
        double[] nCoat = null;
        if (varnished) {
            double[] c = Modes.varnishTexel(normals, at, space.width(), space.height(), coat.blurTexels());
            nCoat = normalize((c[0] * 2 - 1) * lighting.bumpStrength(), (c[1] * 2 - 1) * lighting.bumpStrength(), c[2] * 2 - 1);
        }
        double r = ka * br, g = ka * bg, b = ka * bb;
        for (int i = 0; i < lightPositions.length; i++) {
            double[] lp = lightPositions[i];
            Light light = lights.get(i);
            double[] l;
            double att;
            if (light.directional()) {
                l = lp;   // a light at infinity: one direction for the whole canvas, no falloff
                att = 1;
            } else {
                double dx = lp[0] - p[0], dy = lp[1] - p[1], dz = lp[2] - p[2];
                double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
                l = new double[] {dx / d, dy / d, dz / d};
                att = attenuation(d);
            }
            double nl = dot(n, l);
            if (nl <= 0) continue;   // the light is behind this facet: no diffuse, no highlight
            if (visible != null && visible[i] <= 0) continue;
            // k_s = 0 (RTI's diffuse images) skips the pow: 0 times a finite term is exactly 0
            if (visible != null) att *= visible[i];
            double kd, ks;
            switch (mode.kind()) {
                case SPECULAR_ENHANCEMENT -> {
                    double[] h = normalize(l[0] + view[0], l[1] + view[1], l[2] + view[2]);
                    kd = mode.seDiffuse() * nl;
                    ks = mode.seSpecular() * Math.pow(Math.max(dot(n, h), 0), mode.seExponent());
                }
                case DIFFUSE_GAIN -> {
                    kd = lighting.diffuse() * Math.max(0, Math.min(1, 1 - mode.gain() * (1 - nl)));
                    ks = 0;
                }
                default -> {
                    // k_s = 0 (RTI's diffuse images) skips the pow: 0 times a finite term is exactly 0
                    double spec = lighting.specular() == 0 ? 0 : specular(n, l, view, nl);
                    kd = lighting.diffuse() * nl;
                    ks = lighting.specular() * spec;
                }
            }
            if (varnished) ks += coat.gloss() * Varnish.lobe(nCoat, l, view, coat.roughness());
            r += att * light.red() * (kd * br + ks);
            g += att * light.green() * (kd * bg + ks);
            b += att * light.blue() * (kd * bb + ks);
        }
        if (linearLight) return ReferenceRenderer.pack(encode(r), encode(g), encode(b));
        return ReferenceRenderer.pack(r, g, b);
    }

    private static double encode(double linear) { return Srgb.encode(Math.max(0, Math.min(1, linear))); }

    private double specular(double[] n, double[] l, double[] v, double nl) {
        switch (shading) {
            case PHONG: {
                // reflect(-l, n) = 2(n.l)n - l, the original Phong reflected ray
                double[] refl = {2 * nl * n[0] - l[0], 2 * nl * n[1] - l[1], 2 * nl * n[2] - l[2]};
                return Math.pow(Math.max(dot(refl, v), 0), lighting.shininess());
            }
            case BLINN_PHONG: {
                double[] h = normalize(l[0] + v[0], l[1] + v[1], l[2] + v[2]);
                return Math.pow(Math.max(dot(n, h), 0), lighting.shininess());
            }
            case COOK_TORRANCE: {
                double[] h = normalize(l[0] + v[0], l[1] + v[1], l[2] + v[2]);
                double nh = Math.max(dot(n, h), 1e-4), nv = Math.max(dot(n, v), 1e-4), vh = Math.max(dot(v, h), 1e-4);
                double m2 = lighting.roughness() * lighting.roughness();
                double c2 = nh * nh;
                double beckmann = Math.exp(-(1 - c2) / (c2 * m2)) / (m2 * c2 * c2);
                double fresnel = lighting.f0() + (1 - lighting.f0()) * Math.pow(1 - vh, 5);
                double geometric = Math.min(1, Math.min(2 * nh * nv / vh, 2 * nh * nl / vh));
                // R_s = D F G / ((n.v)(n.l)); the shader then weights it by n.l like the diffuse term
                return beckmann * fresnel * geometric / (nv * nl) * nl;
            }
            default:
                throw new IllegalStateException("no specular term for " + shading);
        }
    }

    private double attenuation(double d) {
        double radius = lighting.attenuationRadius();
        return radius > 0 ? Math.max(0, Math.min(1, 1 - d / radius)) : 1;
    }

    private static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

    private static double[] normalize(double x, double y, double z) {
        double len = Math.sqrt(x * x + y * y + z * z);
        return len == 0 ? new double[] {0, 0, 1} : new double[] {x / len, y / len, z / len};
    }
}
