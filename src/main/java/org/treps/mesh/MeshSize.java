package org.treps.mesh;

/**
 * The printed size of a canvas mesh, in millimetres: the canvas is {@code widthMm} wide (its height follows
 * the image's aspect), the top surface lies at z = baseMm + h * depthMm for height h (0..1), and the
 * underside at z = 0. A base of 0 leaves the top surface alone, without walls or bottom.
 */
public record MeshSize(double widthMm, double depthMm, double baseMm) {
    public static final MeshSize DEFAULT = new MeshSize(200, 2, 2);

    public MeshSize {
        if (!(widthMm > 0 && widthMm < 1e6)) throw new IllegalArgumentException("the width must be above 0 mm (and below 1 km), was " + widthMm);
        if (!(depthMm >= 0 && depthMm < 1e6)) throw new IllegalArgumentException("the relief depth must be 0 mm or more, was " + depthMm);
        if (!(baseMm >= 0 && baseMm < 1e6)) throw new IllegalArgumentException("the base must be 0 mm or more, was " + baseMm);
    }

    /** Whether the mesh is a closed solid (a base under the relief), not the top surface alone. */
    public boolean closed() { return baseMm > 0; }
}
