package org.treps.track;

import java.util.ArrayList;
import java.util.List;
import org.treps.track.PinholeCamera.Ray;
import org.treps.track.WindowEye.Vec;

/**
 * A group of sightings (at most one per camera) taken to be one eye at one moment, the visitor they belong to (null for
 * a new one), and where {@link EyePlacement} puts them. Each ray is the sighting's, moved by how far the visitor walked
 * since its frame was taken.
 */
final class EyeMeasurement {
    final List<Sighting> sightings = new ArrayList<>();
    final List<Ray> rays = new ArrayList<>();
    FusedVisitor visitor;
    Vec point;
    double residual = Double.NaN;
    /** Whether the point is the rays' meeting point (two or more cameras), not one camera's ray and a range. */
    boolean triangulated;
    /** For a new visitor placed by one face's size: how well that size gives the range (m); NaN otherwise. */
    double rangeSd = Double.NaN;

    void add(Sighting s, Ray shifted) {
        sightings.add(s);
        rays.add(shifted);
    }

    /** Keeps only the sightings at these positions, in order. */
    void keep(List<Integer> which) {
        List<Sighting> s = new ArrayList<>();
        List<Ray> r = new ArrayList<>();
        for (int i : which) {
            s.add(sightings.get(i));
            r.add(rays.get(i));
        }
        sightings.clear();
        rays.clear();
        for (int i = 0; i < s.size(); i++) add(s.get(i), r.get(i));
    }
}
