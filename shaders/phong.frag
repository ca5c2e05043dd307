#version 120
// Phong per pixel: ambient + diffuse (n.l) + specular (r.v)^q with the reflected ray r, not Blinn's half vector.
// Only the specular term lives here; the rest of the shader is lit.glsl (spliced in by ShaderSource).
uniform float shininess;

float specularTerm(vec3 n, vec3 l, vec3 v, float nl) {
    vec3 r = reflect(-l, n);
    return pow(max(dot(r, v), 0.0), shininess);
}

#include "lit.glsl"
