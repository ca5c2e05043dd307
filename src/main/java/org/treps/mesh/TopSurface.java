package org.treps.mesh;

/**
 * An adaptive triangulation of a height field's top surface, in pixel units with y up: x 0..width,
 * y 0..height (the canvas), z the height 0..1 at each vertex. Triangles are counter-clockwise seen from
 * +z, three vertex indices each; the canvas edge is covered by edges whose twin is missing.
 *
 * @param maxError the largest |mesh - height| over every pixel centre (and edge node), in height units
 */
public record TopSurface(int width, int height, double[] x, double[] y, float[] z, int[] triangles, double maxError) {
    public int vertexCount() { return x.length; }

    public int triangleCount() { return triangles.length / 3; }
}
