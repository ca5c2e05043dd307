package org.treps.model;

/**
 * Where green points in an exported normal map: an export convention, not part of the surface (a
 * {@link NormalMap} in memory always has +y up). It lives beside NormalMap because the normal map files
 * (io.maps), the exports of the CLI and GUI and the NormalMap filter's default all name it.
 */
public enum YAxis {
    /** OpenGL: +y up, green = up (file suffix _normal_gl); what glTF requires. */
    UP,
    /** DirectX: +y down (file suffix _normal_dx). */
    DOWN
}
