package org.treps.io.capture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.capture.CaptureMaps;
import org.treps.capture.Flatten;
import org.treps.capture.LightSet;
import org.treps.capture.NormalIntegrator;
import org.treps.capture.PhotometricFit;
import org.treps.capture.SphereLights;
import org.treps.model.Progress;

/**
 * Against Blender Cycles' renders of a known relief (scripts/capture/render_truth.py): the normals, the height, the
 * lights found on the sphere, and that a mirrored light convention is caught.
 */
class CaptureTruthTest {
    static CaptureMaps fit(String set, double sx, double sy) throws Exception {
        CycleTruth t = CycleTruth.get();
        return PhotometricFit.fit(CycleTruth.photos(set), CycleTruth.lights(CycleTruth.entries(set), sx, sy), t.sphereMask(), Progress.NONE, () -> false);
    }

    /** Mean angle between fitted and true normals over the pixels in the confidence map's upper half, off the sphere. */
    static double meanErrorDegrees(CaptureMaps m) throws Exception {
        CycleTruth t = CycleTruth.get();
        boolean[] sphere = t.sphereMask();
        float[] n = m.normals().data();
        double sum = 0;
        int count = 0;
        for (int i = 0; i < sphere.length; i++) {
            if (sphere[i] || m.confidence()[i] < 0.5f) continue;
            double d = n[3 * i] * t.normals[3 * i] + n[3 * i + 1] * t.normals[3 * i + 1] + n[3 * i + 2] * t.normals[3 * i + 2];
            sum += Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, d))));
            count++;
        }
        assertTrue(count > sphere.length / 2, "only " + count + " confident pixels of " + sphere.length);
        return sum / count;
    }

    @Test
    void diffuse_normals_within_3_degrees() throws Exception {
        double e = meanErrorDegrees(fit("diffuse", 1, 1));
        assertTrue(e <= 3, "mean normal error " + e + "°");
    }

    @Test
    void varnished_normals_within_6_degrees() throws Exception {
        double e = meanErrorDegrees(fit("varnished", 1, 1));
        assertTrue(e <= 6, "mean normal error " + e + "°");
    }

    @Test
    void a_y_or_x_flipped_light_convention_fails() throws Exception {
        double y = meanErrorDegrees(fit("diffuse", 1, -1)), x = meanErrorDegrees(fit("diffuse", -1, 1));
        assertTrue(y > 3, "y flipped: " + y + "°");
        assertTrue(x > 3, "x flipped: " + x + "°");
    }

    @Test
    void height_within_3_percent_of_the_relief_depth() throws Exception {
        CycleTruth t = CycleTruth.get();
        CaptureMaps m = fit("diffuse", 1, 1);
        float[] weight = new float[t.width * t.height];
        boolean[] sphere = t.sphereMask();
        for (int i = 0; i < weight.length; i++) weight[i] = sphere[i] || m.confidence()[i] <= 0 ? 0 : 1;
        double[] z = NormalIntegrator.integrate(m.normals(), weight);
        // the difference from the truth, less its best-fit plane, over the pixels off the sphere
        double[] diff = new double[z.length];
        for (int i = 0; i < z.length; i++) diff[i] = z[i] - t.height01[i] * t.depthPixels;
        Flatten.PLANE.apply(diff, t.width, t.height, weight);
        double ss = 0;
        int n = 0;
        for (int i = 0; i < z.length; i++) if (weight[i] > 0) { ss += diff[i] * diff[i]; n++; }
        double rms = Math.sqrt(ss / n) / t.depthPixels;
        assertTrue(rms <= 0.03, "height RMS " + 100 * rms + "% of the depth");
    }

    @Test
    void sphere_gives_the_lights_within_2_degrees() throws Exception {
        CycleTruth t = CycleTruth.get();
        List<LpFile.Entry> truth = CycleTruth.entries("diffuse");
        LinearPhotos photos = CycleTruth.photos("diffuse");
        double worst = 0;
        for (int k = 0; k < truth.size(); k++) {
            double[] d = SphereLights.direction(photos.photo(k), t.width, t.height, t.sphere);
            LpFile.Entry e = truth.get(k);
            double len = Math.sqrt(e.x() * e.x() + e.y() * e.y() + e.z() * e.z());
            worst = Math.max(worst, Math.toDegrees(Math.acos(Math.min(1, (d[0] * e.x() + d[1] * e.y() + d[2] * e.z()) / len))));
        }
        assertTrue(worst <= 2, "worst light direction " + worst + "°");
    }

    @Test
    void the_sphere_is_found_near_its_true_outline() throws Exception {
        CycleTruth t = CycleTruth.get();
        SphereLights.Circle found = SphereLights.find(CycleTruth.photos("diffuse")).orElseThrow();
        double off = Math.hypot(found.cx() - t.sphere.cx(), found.cy() - t.sphere.cy());
        assertTrue(off < 1, "centre " + off + " px off: found " + found + ", truth " + t.sphere);
        assertTrue(Math.abs(found.radius() - t.sphere.radius()) < 1, "found " + found + ", truth " + t.sphere);
        // half a pixel on a 38-pixel sphere is about a degree at the rim: the found outline's lights are within 3°
        List<LpFile.Entry> truth = CycleTruth.entries("diffuse");
        LinearPhotos photos = CycleTruth.photos("diffuse");
        for (int k = 0; k < truth.size(); k++) {
            double[] d = SphereLights.direction(photos.photo(k), t.width, t.height, found);
            LpFile.Entry e = truth.get(k);
            double len = Math.sqrt(e.x() * e.x() + e.y() * e.y() + e.z() * e.z());
            double angle = Math.toDegrees(Math.acos(Math.min(1, (d[0] * e.x() + d[1] * e.y() + d[2] * e.z()) / len)));
            assertTrue(angle <= 3, "light " + k + " " + angle + "° off with the found outline");
        }
    }
}
