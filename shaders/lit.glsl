// The part every lit model shares (Phong, Blinn-Phong, Cook-Torrance): a model's .frag file declares its own
// uniforms and  float specularTerm(vec3 n, vec3 l, vec3 v, float nl)  and then includes this file, which
// ShaderSource splices in place of the #include line. Code common to all lit models goes here, once.
// A host may put "#define LIGHT_SLOTS n" (1..4) after #version: a constant loop bound lets the compiler
// unroll the light loop, which llvmpipe cannot do for the uniform count alone.
// The relief switches (docs/rendering.md, "Relief"), each a #define the host adds after #version:
//   SHADOWS    soft cast shadows from the horizon map, per light
//   OCCLUSION  horizon-based ambient occlusion on the ambient term
//   PARALLAX   parallax occlusion mapping for the eye at eyePos (the canvas plane stays put in the frame)
// With any of them the normal texture carries the height (0..1) in alpha and the surface point is raised by it.
// LINEAR_LIGHT shades in linear light (a capture's albedo, docs/rendering.md "Linear light"): the colour texel is
// decoded from sRGB, lit, and the sum encoded back to sRGB; without it the stored colour is lit as it is.
// VARNISH compiles the clear coat in, and modes.glsl lists the inspection modes' switches. Every switch is a define,
// never a uniform flag: llvmpipe runs both sides of a branch, so a feature switched off by uniform still costs its
// full price on every fragment. A host compiles one program per combination it meets (render.ShaderVariant).
#ifndef LIGHT_SLOTS
#define LIGHT_SLOTS 4
#endif
uniform sampler2D colourMap;
uniform sampler2D normalMap;
uniform int lightCount;
uniform vec3 lightPos[LIGHT_SLOTS];    // canvas space: x right, y up, z out, one unit = the canvas width
uniform vec3 lightColour[LIGHT_SLOTS];
uniform vec3 viewerPos;
uniform float aspect;          // canvas height / width
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float attenuationRadius; // 0 = no attenuation
uniform float bumpStrength;
varying vec2 texCoord;
#ifdef VARNISH
uniform float varnish;           // clear-coat gloss (render.Varnish); compiled in only for a coat
uniform float varnishRoughness;  // its Beckmann m
uniform vec2 varnishStep;        // the blur of the coat's normals: tap spacing in texture coordinates
#endif

#if defined(SHADOWS) || defined(OCCLUSION) || defined(PARALLAX)
#define HEIGHT
uniform float depth;             // canvas widths that a height of 1 stands (depth px / image width)
#endif
#if defined(SHADOWS) || defined(OCCLUSION)
uniform sampler2D horizonLow;    // horizon elevation sines of azimuths 0..3 in r,g,b,a, stored as sqrt(sine)
uniform sampler2D horizonHigh;   // azimuths 4..7; azimuth k looks along image (cos k*45deg, sin k*45deg), y down
#endif
#ifdef SHADOWS
uniform float lightSize;         // light diameter, canvas widths
#endif
#ifdef PARALLAX
uniform vec3 eyePos;             // canvas space, like the lights
uniform vec2 texels;             // the normal texture's size in texels
#define PARALLAX_MAX_STEPS 32
#endif

vec3 surfaceNormal(vec3 encoded) {
    vec3 n = encoded * 2.0 - 1.0;
    n.xy *= bumpStrength;
    return normalize(n);
}

#ifdef PARALLAX
// Parallax occlusion mapping: the ray from the eye through this point of the canvas plane is marched down from the
// top of the relief (height 1) to the plane in about one step per texel or output pixel it crosses, whichever is
// larger (1..32), and the crossing between the last sample above the height field and the first below it is
// interpolated linearly. A 4096 canvas drawn 1920 wide thus takes half the steps it would at full size.
vec2 parallaxCoord(vec2 tc) {
    vec3 s = vec3(tc.s, (1.0 - tc.t) * aspect, 0.0);
    vec3 toEye = eyePos - s;
    vec2 top = vec2(toEye.x, -toEye.y / aspect) * (depth / toEye.z);   // texture offset where the ray is at height 1
    vec2 cell = max(fwidth(tc), 1.0 / texels);                          // texture extent of one step
    float steps = clamp(ceil(length(top / cell)), 1.0, float(PARALLAX_MAX_STEPS));
    float dz = 1.0 / steps;
    float z = 1.0, zAbove = 1.0, gapAbove = 0.0;
    for (int i = 0; i <= PARALLAX_MAX_STEPS; i++) {
        float h = texture2D(normalMap, tc + top * z).a;
        if (h >= z) {
            float gapBelow = h - z;
            float t = i == 0 ? 0.0 : gapAbove / (gapAbove + gapBelow);
            return tc + top * mix(zAbove, z, t);
        }
        zAbove = z;
        gapAbove = z - h;
        z = max(z - dz, 0.0);
    }
    return tc;
}
#endif

#ifdef SHADOWS
// How much of a light of diameter lightSize shows above the horizon in its azimuth: the horizon sine is
// interpolated between the two nearest baked azimuths and compared with the light's elevation sine over a
// penumbra as wide as the light's angular size (plus a floor that hides the 8-bit quantisation). No atan: an azimuth
// at angle a < 45 degrees from the light's weighs sin(45 degrees - a) = (cos a - sin a) / sqrt 2, from the cosines and
// sines between the light's direction and the baked ones, the two weights normalised; within 1 % of interpolating
// linearly in angle. Azimuths 4..7 are 0..3 turned half a circle: their cosines and sines are the negated ones. An
// atan and nine mods cost some 12 ms a frame more on llvmpipe (docs/performance.md).
float lightVisible(vec3 toLight, float d, vec4 low, vec4 high) {
    vec2 dir = vec2(toLight.x, -toLight.y) * inversesqrt(max(dot(toLight.xy, toLight.xy), 1e-12));   // image azimuth, y down
    const vec4 C = vec4(1.0, 0.70710678, 0.0, -0.70710678), S = vec4(0.0, 0.70710678, 1.0, 0.70710678);
    vec4 cosines = dir.x * C + dir.y * S, sines = abs(dir.y * C - dir.x * S);
    vec4 wLow = max(cosines - sines, 0.0), wHigh = max(-cosines - sines, 0.0);
    // a light straight above has no azimuth: every weight is 0, the horizon 0, and the light shows
    float horizon = (dot(low, wLow) + dot(high, wHigh)) / max(dot(wLow + wHigh, vec4(1.0)), 1e-6);
    float r = 0.5 * lightSize / d + 0.004;
    return smoothstep(-r, r, toLight.z / d - horizon);
}
#endif

#include "modes.glsl"

#ifdef VARNISH
// Varnish follows the levelled surface: the normal of a 5x5 binomial blur (1 4 6 4 1 in each direction, a
// Gaussian of sigma = one tap spacing) of the normal texture whose taps lie varnishStep apart, on texel centres at
// the texture's own size so GL_NEAREST and GL_LINEAR agree; relief that repeats every two taps vanishes exactly
vec3 varnishNormal(vec2 uv) {
    vec3 blur = vec3(0.0);
    for (int j = -2; j <= 2; j++)
        for (int i = -2; i <= 2; i++) {
            float wi = i == 0 ? 6.0 : (i == 1 || i == -1 ? 4.0 : 1.0);
            float wj = j == 0 ? 6.0 : (j == 1 || j == -1 ? 4.0 : 1.0);
            blur += wi * wj * texture2D(normalMap, uv + vec2(float(i), float(j)) * varnishStep).rgb;
        }
    return surfaceNormal(blur / 256.0);
}

// The coat's highlight, D F G / (4 (n.v)(n.l)) times n.l: normalised Beckmann D, Schlick F with F0 = 0.04
// (a dielectric of index 1.5), the Cook-Torrance G
float varnishLobe(vec3 n, vec3 l, vec3 v) {
    float nl = dot(n, l);
    if (nl <= 0.0) return 0.0;
    vec3 h = normalize(l + v);
    float nh = max(dot(n, h), 1e-4);
    float nv = max(dot(n, v), 1e-4);
    float vh = max(dot(v, h), 1e-4);
    float m2 = varnishRoughness * varnishRoughness;
    float c2 = nh * nh;
    float beckmann = exp(-(1.0 - c2) / (c2 * m2)) / (3.14159265 * m2 * c2 * c2);
    float fresnel = 0.04 + 0.96 * pow(1.0 - vh, 5.0);
    float geometric = min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
    return beckmann * fresnel * geometric / (4.0 * nv);
}
#endif

#ifdef LINEAR_LIGHT
// the sRGB transfer curve (IEC 61966-2-1) both ways, per channel; render.reference.PixelShader has the same
vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

vec3 linearToSrgb(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
#endif

// the seed's bounding-sphere falloff: full strength at the light, nothing beyond the radius
float attenuation(float d) {
    return attenuationRadius > 0.0 ? clamp(1.0 - d / attenuationRadius, 0.0, 1.0) : 1.0;
}

void main() {
    vec2 uv = texCoord;
#ifdef PARALLAX
    uv = parallaxCoord(texCoord);
#endif
    vec4 normalTexel = texture2D(normalMap, uv);
    normalTexel.rgb = modeNormalTexel(uv, normalTexel.rgb);
    vec3 n = surfaceNormal(normalTexel.rgb);
#ifdef MODE_NORMALS
    gl_FragColor = vec4((n + 1.0) * 0.5, 1.0);   // the normal map as colour, (n+1)/2, green up
#else
    vec3 texel = texture2D(colourMap, uv).rgb;
#ifdef LINEAR_LIGHT
    texel = srgbToLinear(texel);
#endif
    vec3 base = modeAlbedo(texel);
    vec3 p = vec3(uv.s, (1.0 - uv.t) * aspect, 0.0);
#ifdef HEIGHT
    p.z = normalTexel.a * depth;
#endif
    vec3 v = normalize(viewerPos - p);
    float open = 1.0;
#if defined(SHADOWS) || defined(OCCLUSION)
    vec4 low = texture2D(horizonLow, uv), high = texture2D(horizonHigh, uv);
    low *= low;
    high *= high;
#endif
#ifdef OCCLUSION
    open = 1.0 - (dot(low, vec4(1.0)) + dot(high, vec4(1.0))) * 0.125;
#endif
    vec3 sum = ambient * open * base;
#ifdef VARNISH
    // compiled only for a coat in default shading (the inspection modes show the paint alone): its 25 taps double a frame
    vec3 nCoat = varnishNormal(uv);
#endif
    for (int i = 0; i < LIGHT_SLOTS; i++) {
        if (i >= lightCount) break;
        vec3 toLight = lightPos[i] - p;
        float d = length(toLight);
        bool atInfinity = lightAtInfinity[i].x > 0.5;
        if (atInfinity) {   // a direction, one for the whole canvas; d = 1 gives its shadow the penumbra of lightSize at one width
            toLight = lightPos[i];
            d = 1.0;
        }
        vec3 l = toLight / d;
        float nl = dot(n, l);
        if (nl <= 0.0) continue;   // light behind this facet: no diffuse, no highlight
        float lit = atInfinity ? 1.0 : attenuation(d);
#ifdef SHADOWS
        lit *= lightVisible(toLight, d, low, high);
#endif
        vec3 light = modeLight(base, n, l, v, nl);
#ifdef VARNISH
        light += vec3(varnish * varnishLobe(nCoat, l, v));
#endif
        sum += lit * lightColour[i] * light;
    }
#ifdef LINEAR_LIGHT
    gl_FragColor = vec4(linearToSrgb(clamp(sum, 0.0, 1.0)), 1.0);
#else
    gl_FragColor = vec4(clamp(sum, 0.0, 1.0), 1.0);
#endif
#endif
}
