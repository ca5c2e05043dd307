#version 120
// The seed's simple flat canvas: the colour texture, unlit.
uniform sampler2D colourMap;
varying vec2 texCoord;

void main() {
    gl_FragColor = vec4(texture2D(colourMap, texCoord).rgb, 1.0);
}
