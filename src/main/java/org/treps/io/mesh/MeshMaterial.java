package org.treps.io.mesh;

import org.treps.model.HeightMap;

/**
 * What a GLB's material carries beyond the colour and normal maps: ambient occlusion (1 open, 0 walled in), the
 * paint's roughness per texel (glTF perceptual roughness), and a varnish coat as KHR_materials_clearcoat.
 *
 * @param occlusion        open sky per texel, the size of the colour image
 * @param roughness        one value in 0..1 per texel, rows top first
 * @param varnish          the coat's gloss 0..1 (0: no coat, no extension)
 * @param varnishRoughness the coat's Beckmann slope m (render.Varnish); glTF's clearcoat roughness is sqrt(m), since m ~ GGX alpha
 */
public record MeshMaterial(HeightMap occlusion, float[] roughness, double varnish, double varnishRoughness) {
    public MeshMaterial {
        if (roughness.length != occlusion.width() * occlusion.height())
            throw new IllegalArgumentException("roughness has " + roughness.length + " values for a " + occlusion.width() + "x" + occlusion.height() + " map");
        if (!(varnish >= 0 && varnish <= 1)) throw new IllegalArgumentException("varnish gloss must lie in 0..1, was " + varnish);
        if (!(varnishRoughness > 0 && varnishRoughness <= 1)) throw new IllegalArgumentException("varnish roughness must lie in (0, 1], was " + varnishRoughness);
    }

    /** glTF's clearcoatRoughnessFactor for the coat. */
    double clearcoatRoughness() { return Math.sqrt(varnishRoughness); }

    /** glTF's occlusion (R) and metallic-roughness (G roughness, B metallic 0) in one RGB texture, as engines pack them. */
    byte[] occlusionRoughnessMetallic() {
        float[] ao = occlusion.data();
        byte[] rgb = new byte[3 * ao.length];
        for (int i = 0; i < ao.length; i++) {
            rgb[3 * i] = (byte) Math.round(Math.max(0, Math.min(1, ao[i])) * 255);
            rgb[3 * i + 1] = (byte) Math.round(Math.max(0, Math.min(1, roughness[i])) * 255);
        }
        return rgb;
    }
}
