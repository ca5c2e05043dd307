package org.treps.capture;

import java.util.List;

/**
 * The directions towards the lights of a capture, one a photo, unit vectors in the camera frame (x to the
 * image's right, y to its top, z towards the camera), as an LP file gives them. Immutable.
 */
public final class LightSet {
    /** Below this, the smallest eigenvalue of the mean of l lᵀ, the lights lie (nearly) in one plane through the camera. */
    static final double MIN_SPREAD = 1e-3;

    private final double[] xyz;

    private LightSet(double[] xyz) { this.xyz = xyz; }

    /**
     * @param directions at least 3, each of length 3 and non-zero (normalised here)
     * @throws IllegalArgumentException saying which direction is wrong, or that the set is degenerate
     */
    public static LightSet of(List<double[]> directions) {
        if (directions.size() < 3)
            throw new IllegalArgumentException("photometric stereo needs at least 3 photos under different lights, got " + directions.size());
        double[] xyz = new double[3 * directions.size()];
        for (int k = 0; k < directions.size(); k++) {
            double[] d = directions.get(k);
            double len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if (!(len > 1e-9) || !Double.isFinite(len))
                throw new IllegalArgumentException("light " + (k + 1) + " has a direction of zero length");
            for (int c = 0; c < 3; c++) xyz[3 * k + c] = d[c] / len;
        }
        LightSet set = new LightSet(xyz);
        double spread = set.spread();
        if (spread < MIN_SPREAD)
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "the %d light directions lie in one plane (spread %.1e), so the normals cannot be solved; move the lamp to more heights and sides",
                    directions.size(), spread));
        return set;
    }

    public int count() { return xyz.length / 3; }
    public double x(int k) { return xyz[3 * k]; }
    public double y(int k) { return xyz[3 * k + 1]; }
    public double z(int k) { return xyz[3 * k + 2]; }

    /** The light's elevation above the canvas plane, degrees. */
    public double elevationDegrees(int k) { return Math.toDegrees(Math.asin(Math.max(-1, Math.min(1, z(k))))); }

    /** The light's azimuth, degrees anticlockwise from the image's right. */
    public double azimuthDegrees(int k) { return Math.toDegrees(Math.atan2(y(k), x(k))); }

    /** The smallest eigenvalue of the mean of l lᵀ: 0 for coplanar lights, 1/3 for lights spread evenly over a sphere. */
    public double spread() {
        double[] m = new double[6];
        for (int k = 0; k < count(); k++) {
            double lx = x(k), ly = y(k), lz = z(k);
            m[0] += lx * lx; m[1] += lx * ly; m[2] += lx * lz; m[3] += ly * ly; m[4] += ly * lz; m[5] += lz * lz;
        }
        for (int i = 0; i < 6; i++) m[i] /= count();
        return Sym3.smallestEigenvalue(m[0], m[1], m[2], m[3], m[4], m[5]);
    }
}
