#version 120
// Cook-Torrance: specular = D F G / ((n.v)(n.l)), weighted by n.l; the seed report's equations 2.4 to 2.8.
// Only the specular term lives here; the rest of the shader is lit.glsl (spliced in by ShaderSource).
uniform float roughness;   // m, rms slope of the microfacets
uniform float f0;          // Fresnel reflectance at normal incidence

float specularTerm(vec3 n, vec3 l, vec3 v, float nl) {
    vec3 h = normalize(l + v);
    float nh = max(dot(n, h), 1e-4);
    float nv = max(dot(n, v), 1e-4);
    float vh = max(dot(v, h), 1e-4);
    float m2 = roughness * roughness;
    float c2 = nh * nh;
    float beckmann = exp(-(1.0 - c2) / (c2 * m2)) / (m2 * c2 * c2);
    float fresnel = f0 + (1.0 - f0) * pow(1.0 - vh, 5.0);
    float geometric = min(1.0, min(2.0 * nh * nv / vh, 2.0 * nh * nl / vh));
    return beckmann * fresnel * geometric / (nv * nl) * nl;
}

#include "lit.glsl"
