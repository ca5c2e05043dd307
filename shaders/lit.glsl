// The part every lit model shares (Phong, Blinn-Phong, Cook-Torrance): a model's .frag file declares its own
// uniforms and  float specularTerm(vec3 n, vec3 l, vec3 v, float nl)  and then includes this file, which
// ShaderSource splices in place of the #include line. Code common to all lit models goes here, once.
// A host may put "#define LIGHT_SLOTS n" (1..4) after #version: a constant loop bound lets the compiler
// unroll the light loop, which llvmpipe cannot do for the uniform count alone.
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

vec3 surfaceNormal() {
    vec3 n = texture2D(normalMap, texCoord).rgb * 2.0 - 1.0;
    n.xy *= bumpStrength;
    return normalize(n);
}

// the seed's bounding-sphere falloff: full strength at the light, nothing beyond the radius
float attenuation(float d) {
    return attenuationRadius > 0.0 ? clamp(1.0 - d / attenuationRadius, 0.0, 1.0) : 1.0;
}

void main() {
    vec3 base = texture2D(colourMap, texCoord).rgb;
    vec3 p = vec3(texCoord.s, (1.0 - texCoord.t) * aspect, 0.0);
    vec3 n = surfaceNormal();
    vec3 v = normalize(viewerPos - p);
    vec3 sum = ambient * base;
    for (int i = 0; i < LIGHT_SLOTS; i++) {
        if (i >= lightCount) break;
        vec3 toLight = lightPos[i] - p;
        float d = length(toLight);
        vec3 l = toLight / d;
        float nl = dot(n, l);
        if (nl <= 0.0) continue;   // light behind this facet: no diffuse, no highlight
        sum += attenuation(d) * lightColour[i] * (diffuse * nl * base + specular * specularTerm(n, l, v, nl));
    }
    gl_FragColor = vec4(clamp(sum, 0.0, 1.0), 1.0);
}
