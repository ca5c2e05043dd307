#version 120
// Shared by every shading model: the canvas quad carries texture coordinates with (0,0) at the
// painting's top-left; all lighting happens per fragment in canvas space (docs/rendering.md).
varying vec2 texCoord;

void main() {
    texCoord = gl_MultiTexCoord0.st;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
