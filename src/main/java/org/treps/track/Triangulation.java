package org.treps.track;

import java.util.List;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/**
 * The point nearest to two or more rays (least squares over the squared distances to each line) and how far the
 * rays miss it. Pure math. Rays that really see the same eye meet within the detector's noise (a pixel of a camera
 * 2 m away is about 7 mm); rays of two different faces usually miss each other by far more, which is what the
 * residual check in {@link SightingAssociation} rejects.
 */
public final class Triangulation {
    private Triangulation() {}

    /**
     * @param point    the point nearest to all rays
     * @param residual the root mean square of its distances from the rays, metres
     */
    public record Result(Vec point, double residual) {}

    /**
     * The nearest point to {@code rays} (at least two, not all parallel): the solution of
     * sum (I - d d^T) p = sum (I - d d^T) o over rays of origin o and unit direction d. Null when the rays are parallel
     * (the system is singular: no single nearest point).
     */
    public static Result nearest(List<Ray> rays) {
        if (rays.size() < 2) throw new IllegalArgumentException("need two rays or more, got " + rays.size());
        double[][] a = new double[3][3];
        double[] b = new double[3];
        for (Ray r : rays) {
            double[] d = {r.direction().x(), r.direction().y(), r.direction().z()};
            double[] o = {r.origin().x(), r.origin().y(), r.origin().z()};
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double m = (i == j ? 1 : 0) - d[i] * d[j];
                    a[i][j] += m;
                    b[i] += m * o[j];
                }
        }
        double det = det(a);
        // parallel rays leave a direction unconstrained: the determinant of the summed projectors vanishes
        if (Math.abs(det) < 1e-9 * rays.size() * rays.size() * rays.size()) return null;
        Vec p = new Vec(det(replace(a, 0, b)) / det, det(replace(a, 1, b)) / det, det(replace(a, 2, b)) / det);
        double sum = 0;
        for (Ray r : rays) sum += Math.pow(r.distance(p), 2);
        return new Result(p, Math.sqrt(sum / rays.size()));
    }

    private static double[][] replace(double[][] a, int column, double[] b) {
        double[][] m = {a[0].clone(), a[1].clone(), a[2].clone()};
        for (int i = 0; i < 3; i++) m[i][column] = b[i];
        return m;
    }

    private static double det(double[][] m) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }
}
