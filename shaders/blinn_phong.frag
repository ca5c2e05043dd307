#version 120
// Blinn-Phong: like phong.frag with (n.h)^q, h the half vector between light and viewer.
// Only the specular term lives here; the rest of the shader is lit.glsl (spliced in by ShaderSource).
uniform float shininess;

float specularTerm(vec3 n, vec3 l, vec3 v, float nl) {
    vec3 h = normalize(l + v);
    return pow(max(dot(n, h), 0.0), shininess);
}

#include "lit.glsl"
