package org.treps.render;

/**
 * The space the shading equations work in: the canvas spans x 0..1 and y 0..aspect (aspect = height/width)
 * in the z = 0 plane, +x right, +y up, +z towards the viewer, one unit = one canvas width. It matches
 * {@link org.treps.model.NormalMap}'s axes, so normals need no conversion; only the y-down canvas
 * coordinates of lights and the viewer are flipped here.
 */
public record CanvasSpace(int width, int height) {
    public CanvasSpace {
        if (width < 1 || height < 1) throw new IllegalArgumentException("canvas must be at least 1x1, was " + width + "x" + height);
    }

    /** A canvas of {@code width x height} texels (the texture's size; the unsharp mode samples texel neighbours). */
    public static CanvasSpace of(int width, int height) { return new CanvasSpace(width, height); }

    /** height / width */
    public double aspect() { return (double) height / width; }

    /** A point given in canvas units (x,y 0..1 from the top-left, y down; z in widths) as x,y,z here. */
    public double[] point(double x, double y, double z) {
        return new double[] {x, (1 - y) * aspect(), z};
    }

    /** A point light's position here, or a directional light's unit direction (already in these axes). */
    public double[] light(Light l) { return l.directional() ? new double[] {l.x(), l.y(), l.z()} : point(l.x(), l.y(), l.z()); }

    public double[] viewer(Lighting l) { return point(l.viewerX(), l.viewerY(), l.viewerZ()); }

    /** The centre of the canvas. */
    public double[] centre() { return point(0.5, 0.5, 0); }
}
