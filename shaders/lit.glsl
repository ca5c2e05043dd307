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
uniform float shadowStrength;    // 1 casts shadows, 0 lets a host switch them off without recompiling
#endif
#ifdef OCCLUSION
uniform float occlusionStrength; // 1 applies the occlusion, 0 ignores it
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
// top of the relief (height 1) to the plane in about one step per texel it crosses (1..32), and the crossing
// between the last sample above the height field and the first below it is interpolated linearly.
vec2 parallaxCoord(vec2 tc) {
    vec3 s = vec3(tc.s, (1.0 - tc.t) * aspect, 0.0);
    vec3 toEye = eyePos - s;
    vec2 top = vec2(toEye.x, -toEye.y / aspect) * (depth / toEye.z);   // texture offset where the ray is at height 1
    float steps = clamp(ceil(length(top * texels)), 1.0, float(PARALLAX_MAX_STEPS));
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
// penumbra as wide as the light's angular size (plus a floor that hides the 8-bit quantisation).
float lightVisible(vec3 toLight, float d, vec4 low, vec4 high) {
    float az = mod(atan(-toLight.y, toLight.x) * 1.2732395 + 8.0, 8.0);   // image azimuth in units of 45 degrees
    vec4 wLow = max(1.0 - abs(mod(az - vec4(0.0, 1.0, 2.0, 3.0) + 4.0, 8.0) - 4.0), 0.0);
    vec4 wHigh = max(1.0 - abs(mod(az - vec4(4.0, 5.0, 6.0, 7.0) + 4.0, 8.0) - 4.0), 0.0);
    float horizon = dot(low, wLow) + dot(high, wHigh);
    float r = 0.5 * lightSize / d + 0.004;
    return mix(1.0, smoothstep(-r, r, toLight.z / d - horizon), shadowStrength);
}
#endif

#include "modes.glsl"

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
    vec3 base = texture2D(colourMap, uv).rgb;
    vec3 p = vec3(uv.s, (1.0 - uv.t) * aspect, 0.0);
#ifdef HEIGHT
    p.z = normalTexel.a * depth;
#endif
    vec3 n = surfaceNormal(normalTexel.rgb);
    if (renderMode == MODE_NORMALS) {   // the normal map as colour, (n+1)/2, green up
        gl_FragColor = vec4((n + 1.0) * 0.5, 1.0);
        return;
    }
    base = modeAlbedo(base);
    vec3 v = normalize(viewerPos - p);
    float open = 1.0;
#if defined(SHADOWS) || defined(OCCLUSION)
    vec4 low = texture2D(horizonLow, uv), high = texture2D(horizonHigh, uv);
    low *= low;
    high *= high;
#endif
#ifdef OCCLUSION
    open = 1.0 - occlusionStrength * (dot(low, vec4(1.0)) + dot(high, vec4(1.0))) * 0.125;
#endif
    vec3 sum = ambient * open * base;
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
        sum += lit * lightColour[i] * modeLight(base, n, l, v, nl);
    }
    gl_FragColor = vec4(clamp(sum, 0.0, 1.0), 1.0);
}
