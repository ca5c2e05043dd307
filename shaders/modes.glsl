// RTIViewer's inspection modes and directional lights (docs/rendering.md, "Inspection modes"), spliced into
// lit.glsl after its uniforms. The mode is a compile-time switch: the host (render.ShaderVariant) adds at most one of
//   MODE_NORMALS  MODE_SPECULAR_ENHANCEMENT  MODE_DIFFUSE_GAIN  MODE_UNSHARP
// after #version, and none for default shading and raking (default shading under a light the host presets).
// Not a uniform: llvmpipe evaluates both sides of a branch, and a uniform mode switch ran the unsharp mask's nine
// texture reads and every mode's lighting on every fragment, tripling a plain Phong frame (docs/performance.md).
#define SE_GREY 0.75
uniform vec3 lightAtInfinity[LIGHT_SLOTS]; // x = 1: lightPos[i] is the unit direction towards a light at infinity
#if defined(MODE_SPECULAR_ENHANCEMENT)
uniform float seDiffuse;       // grey diffuse weight
uniform float seSpecular;      // highlight weight
uniform float seExponent;      // Blinn exponent of the highlight
#elif defined(MODE_DIFFUSE_GAIN)
uniform float gain;            // n.l falls away from its peak this much faster
#elif defined(MODE_UNSHARP)
uniform float unsharpGain;     // weight of the normals' high-pass
uniform vec2 unsharpStep;      // the blur's reach in texture coordinates (radius texels / texture size)
#endif

// unsharp masking of the normals: the encoded normal plus gain times its difference from a 3x3 tent blur whose
// taps lie unsharpStep apart (on texel centres at the texture's own size); linear, so it commutes with the decoding
vec3 modeNormalTexel(vec2 uv, vec3 encoded) {
#ifdef MODE_UNSHARP
    vec3 blur = vec3(0.0);
    for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++) {
            float w = (i == 0 ? 2.0 : 1.0) * (j == 0 ? 2.0 : 1.0);
            blur += w * texture2D(normalMap, uv + vec2(float(i), float(j)) * unsharpStep).rgb;
        }
    return encoded + unsharpGain * (encoded - blur / 16.0);
#else
    return encoded;
#endif
}

// specular enhancement paints the canvas grey, so only the shape shows
vec3 modeAlbedo(vec3 base) {
#ifdef MODE_SPECULAR_ENHANCEMENT
    return vec3(SE_GREY);
#else
    return base;
#endif
}

// one light's contribution (before its colour, attenuation and shadow) in the current mode
vec3 modeLight(vec3 albedo, vec3 n, vec3 l, vec3 v, float nl) {
#if defined(MODE_SPECULAR_ENHANCEMENT)
    return seDiffuse * nl * albedo + vec3(seSpecular * pow(max(dot(n, normalize(l + v)), 0.0), seExponent));
#elif defined(MODE_DIFFUSE_GAIN)   // RTIViewer's gain on exact normals: the deficit 1 - n.l from the peak, times gain
    return diffuse * clamp(1.0 - gain * (1.0 - nl), 0.0, 1.0) * albedo;
#else
    return diffuse * nl * albedo + specular * specularTerm(n, l, v, nl);
#endif
}
