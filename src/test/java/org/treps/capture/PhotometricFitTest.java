package org.treps.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.Progress;

class PhotometricFitTest {
    /** Lights at the given elevations, four azimuths each, turned ring by ring (as the Blender truth has them). */
    static List<double[]> ring(double... elevations) {
        List<double[]> out = new ArrayList<>();
        for (int r = 0; r < elevations.length; r++)
            for (int k = 0; k < 4; k++) {
                double az = Math.toRadians(90 * k + 37 * r + 10), e = Math.toRadians(elevations[r]);
                out.add(new double[] {Math.cos(e) * Math.cos(az), Math.cos(e) * Math.sin(az), Math.sin(e)});
            }
        return out;
    }

    /** Photos rendered from a normal field and an albedo: I_c = albedo_c max(0, n·l), then an optional corruption. */
    record Synthetic(int width, int height, float[] normals, float[] albedo, LightSet lights, Corruption corruption) implements PhotoSet {
        interface Corruption { float apply(int photo, int pixel, float value); }
        @Override public int count() { return lights.count(); }
        @Override public Photo photo(int k) {
            return (y, rgb) -> {
                for (int x = 0; x < width; x++) {
                    int i = y * width + x;
                    double s = Math.max(0, normals[3 * i] * lights.x(k) + normals[3 * i + 1] * lights.y(k) + normals[3 * i + 2] * lights.z(k));
                    for (int c = 0; c < 3; c++) {
                        float v = (float) (albedo[3 * i + c] * s);
                        rgb[3 * x + c] = Math.min(1, corruption == null ? v : corruption.apply(k, i, v));
                    }
                }
            };
        }
    }

    static float[] uniform(int n, double nx, double ny) {
        double len = Math.sqrt(nx * nx + ny * ny + 1);
        float[] out = new float[3 * n];
        for (int i = 0; i < n; i++) { out[3 * i] = (float) (nx / len); out[3 * i + 1] = (float) (ny / len); out[3 * i + 2] = (float) (1 / len); }
        return out;
    }

    static float[] colour(int n, float r, float g, float b) {
        float[] out = new float[3 * n];
        for (int i = 0; i < n; i++) { out[3 * i] = r; out[3 * i + 1] = g; out[3 * i + 2] = b; }
        return out;
    }

    static CaptureMaps fit(PhotoSet s, LightSet l) {
        return PhotometricFit.fit(s, l, null, Progress.NONE, () -> false);
    }

    static double angleDegrees(float[] a, int i, float[] b, int j) {
        double d = a[3 * i] * b[3 * j] + a[3 * i + 1] * b[3 * j + 1] + a[3 * i + 2] * b[3 * j + 2];
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, d))));
    }

    @Test
    void a_tilted_plane_under_known_lights_gives_its_normal_and_albedo_exactly() {
        LightSet lights = LightSet.of(ring(20, 45, 60));
        int w = 7, h = 5, n = w * h;
        float[] normal = uniform(n, 0.3, -0.2);
        CaptureMaps m = fit(new Synthetic(w, h, normal, colour(n, 0.6f, 0.4f, 0.2f), lights, null), lights);
        for (int i = 0; i < n; i++) {
            assertTrue(angleDegrees(m.normals().data(), i, normal, i) < 0.05, "pixel " + i);
            assertEquals(0.6, m.albedo()[3 * i], 1e-4);
            assertEquals(0.4, m.albedo()[3 * i + 1], 1e-4);
            assertEquals(0.2, m.albedo()[3 * i + 2], 1e-4);
            assertTrue(m.confidence()[i] > 0.9, "confidence " + m.confidence()[i]);
        }
    }

    @Test
    void a_hemisphere_gives_the_sphere_normals_despite_its_attached_shadows() {
        LightSet lights = LightSet.of(ring(15, 25, 35, 45, 55, 65));
        int size = 41, n = size * size;
        float[] normal = new float[3 * n];
        boolean[] inside = new boolean[n];
        for (int y = 0; y < size; y++) for (int x = 0; x < size; x++) {
            double u = (x - 20) / 21.0, v = (20 - y) / 21.0, r2 = u * u + v * v;
            int i = y * size + x;
            if (r2 > 0.8) { normal[3 * i + 2] = 1; continue; }   // steeper than 63°: too few lights see it for a clean test
            inside[i] = true;
            normal[3 * i] = (float) u; normal[3 * i + 1] = (float) v; normal[3 * i + 2] = (float) Math.sqrt(1 - r2);
        }
        CaptureMaps m = fit(new Synthetic(size, size, normal, colour(n, 0.5f, 0.5f, 0.5f), lights, null), lights);
        double worst = 0;
        for (int i = 0; i < n; i++) if (inside[i]) worst = Math.max(worst, angleDegrees(m.normals().data(), i, normal, i));
        assertTrue(worst < 0.5, "worst normal error " + worst + "°");
    }

    @Test
    void cast_shadows_and_highlights_are_left_out_of_the_fit() {
        LightSet lights = LightSet.of(ring(15, 25, 35, 45, 55, 65));
        int w = 16, h = 16, n = w * h;
        float[] normal = uniform(n, -0.25, 0.15);
        Random rnd = new Random(3);
        // each pixel: 4 photos in cast shadow (near black), 2 with a highlight on top of the diffuse light
        int[][] shadowed = new int[n][], glinting = new int[n][];
        for (int i = 0; i < n; i++) {
            shadowed[i] = new int[] {rnd.nextInt(24), rnd.nextInt(24), rnd.nextInt(24), rnd.nextInt(24)};
            glinting[i] = new int[] {rnd.nextInt(24), rnd.nextInt(24)};
        }
        Synthetic.Corruption corrupt = (k, i, v) -> {
            for (int s : shadowed[i]) if (s == k) return 0.02f * v;
            for (int g : glinting[i]) if (g == k) return v + 0.5f;
            return v;
        };
        CaptureMaps robust = fit(new Synthetic(w, h, normal, colour(n, 0.5f, 0.45f, 0.4f), lights, corrupt), lights);
        double mean = 0;
        for (int i = 0; i < n; i++) mean += angleDegrees(robust.normals().data(), i, normal, i) / n;
        assertTrue(mean < 1.0, "mean error " + mean + "° with shadows and highlights");
        // the same corruption through one plain least-squares solve, to show the test has teeth
        assertTrue(plainLeastSquaresError(lights, normal, corrupt, n) > 5 * Math.max(mean, 0.2), "plain least squares is fooled");
    }

    private static double plainLeastSquaresError(LightSet lights, float[] normal, Synthetic.Corruption corrupt, int n) {
        double mean = 0;
        for (int i = 0; i < n; i++) {
            double[] a = new double[6], b = new double[3];
            for (int k = 0; k < lights.count(); k++) {
                double lx = lights.x(k), ly = lights.y(k), lz = lights.z(k);
                double s = Math.max(0, normal[3 * i] * lx + normal[3 * i + 1] * ly + normal[3 * i + 2] * lz);
                double L = Math.min(1, corrupt.apply(k, i, (float) (0.46 * s)));
                a[0] += lx * lx; a[1] += lx * ly; a[2] += lx * lz; a[3] += ly * ly; a[4] += ly * lz; a[5] += lz * lz;
                b[0] += L * lx; b[1] += L * ly; b[2] += L * lz;
            }
            double[] g = new double[3];
            Sym3.solve(a[0], a[1], a[2], a[3], a[4], a[5], b[0], b[1], b[2], 0, g);
            double len = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
            float[] got = {(float) (g[0] / len), (float) (g[1] / len), (float) (g[2] / len)};
            mean += angleDegrees(got, 0, normal, i) / n;
        }
        return mean;
    }

    @Test
    void the_pixel_by_pixel_fit_of_held_photos_agrees_with_the_streamed_one() {
        LightSet lights = LightSet.of(ring(15, 25, 35, 45, 55, 65));
        int w = 37, h = 23, n = w * h;
        Random rnd = new Random(11);
        float[][] surface = randomSurface(n, rnd);
        int[] glint = glints(n, rnd);
        Synthetic streamed = new Synthetic(w, h, surface[0], surface[1], lights, (k, i, v) -> k == glint[i] ? v + 0.4f : (k + i) % 7 == 0 ? 0 : v);
        boolean[] ex = new boolean[n];
        ex[5] = ex[400] = true;
        CaptureMaps a = PhotometricFit.fit(streamed, lights, ex, Progress.NONE, () -> false);
        CaptureMaps b = PhotometricFit.fit(held(streamed), lights, ex, Progress.NONE, () -> false);
        // the streamed sums are floats a pixel, the held ones doubles: equal to float rounding
        int off = 0;
        for (int i = 0; i < n; i++) if (worstDifference(a, b, i) > 1e-4) off++;
        assertEquals(0, off, "pixels where the two fits differ by more than 1e-4");
        assertEquals(1, b.normals().z(5, 0), 0, "excluded");
    }

    /**
     * The lane fit across more than one run of lanes (a row of 301 pixels is 256 + 45), with pixels whose fit fails
     * (only two lit observations: the first fit's weights blended in, then left flat with no confidence), clipped glints,
     * black samples and excluded pixels, against the streamed fit.
     */
    @Test
    void the_lane_fit_agrees_with_the_streamed_one_across_runs_of_lanes_and_failed_pixels() {
        LightSet lights = LightSet.of(ring(15, 25, 35, 45, 55, 65));
        int w = 301, h = 3, n = w * h;
        Random rnd = new Random(12);
        float[][] surface = randomSurface(n, rnd);
        int[] glint = glints(n, rnd);
        Synthetic streamed = new Synthetic(w, h, surface[0], surface[1], lights,
                (k, i, v) -> i % 37 == 3 ? (k < 2 ? v : 0) : k == glint[i] ? v + 0.6f : (k + i) % 7 == 0 ? 0 : v);
        boolean[] ex = new boolean[n];
        ex[255] = ex[256] = ex[600] = true;
        CaptureMaps a = PhotometricFit.fit(streamed, lights, ex, Progress.NONE, () -> false);
        CaptureMaps b = PhotometricFit.fit(held(streamed), lights, ex, Progress.NONE, () -> false);
        int off = 0, failed = 0;
        for (int i = 0; i < n; i++) {
            if (worstDifference(a, b, i) > 1e-4) off++;
            if (i % 37 == 3 && b.confidence()[i] == 0 && b.normals().z(i % w, i / w) == 1) failed++;
        }
        assertEquals(0, off, "pixels where the two fits differ by more than 1e-4");
        assertEquals((n + 33) / 37, failed, "pixels with two lit photos: flat, no confidence");
        assertEquals(1, b.normals().z(255, 0), 0, "excluded");
        assertEquals(0, b.albedo()[3 * 256], 0, "excluded");
    }

    /** Normals tilted by a seeded Gaussian (σ 0.4 in slope) and albedo in 0.1..0.9, per pixel: {normals, albedo}. */
    private static float[][] randomSurface(int n, Random rnd) {
        float[] normal = new float[3 * n], albedo = new float[3 * n];
        for (int i = 0; i < n; i++) {
            double nx = rnd.nextGaussian() * 0.4, ny = rnd.nextGaussian() * 0.4, len = Math.sqrt(nx * nx + ny * ny + 1);
            normal[3 * i] = (float) (nx / len); normal[3 * i + 1] = (float) (ny / len); normal[3 * i + 2] = (float) (1 / len);
            for (int c = 0; c < 3; c++) albedo[3 * i + c] = 0.1f + 0.8f * rnd.nextFloat();
        }
        return new float[][] {normal, albedo};
    }

    /** For each pixel, the one photo of 24 in which it glints. */
    private static int[] glints(int n, Random rnd) {
        int[] glint = new int[n];
        for (int i = 0; i < n; i++) glint[i] = rnd.nextInt(24);
        return glint;
    }

    /** The same photos, offered as held in memory, so the fit takes its pixel-by-pixel path. */
    private static PhotoSet held(PhotoSet streamed) {
        return new PhotoSet() {
            @Override public int count() { return streamed.count(); }
            @Override public int width() { return streamed.width(); }
            @Override public int height() { return streamed.height(); }
            @Override public boolean held() { return true; }
            @Override public Photo photo(int k) { return streamed.photo(k); }
        };
    }

    /** The largest difference at pixel {@code i} between two fits' confidence, normal and albedo. */
    private static double worstDifference(CaptureMaps a, CaptureMaps b, int i) {
        double worst = Math.abs(a.confidence()[i] - b.confidence()[i]);
        for (int c = 0; c < 3; c++) {
            worst = Math.max(worst, Math.abs(a.normals().data()[3 * i + c] - b.normals().data()[3 * i + c]));
            worst = Math.max(worst, Math.abs(a.albedo()[3 * i + c] - b.albedo()[3 * i + c]));
        }
        return worst;
    }

    @Test
    void a_pixel_with_fewer_than_three_usable_observations_gets_no_confidence() {
        LightSet lights = LightSet.of(ring(20, 45, 60));
        int w = 4, h = 1, n = w * h;
        // pixel 0 is clipped in all but two photos
        Synthetic.Corruption corrupt = (k, i, v) -> i == 0 && k >= 2 ? 1f : v;
        CaptureMaps m = fit(new Synthetic(w, h, uniform(n, 0, 0), colour(n, 0.5f, 0.5f, 0.5f), lights, corrupt), lights);
        assertEquals(0, m.confidence()[0], 1e-6);
        assertEquals(1, m.normals().z(0, 0), 1e-6, "not guessed: left flat");
        assertTrue(m.confidence()[1] > 0.9);
    }

    @Test
    void excluded_pixels_are_left_flat_with_no_confidence() {
        LightSet lights = LightSet.of(ring(20, 45, 60));
        int n = 6;
        boolean[] ex = {false, true, false, false, false, false};
        CaptureMaps m = PhotometricFit.fit(new Synthetic(6, 1, uniform(n, 0.4, 0.4), colour(n, 0.5f, 0.5f, 0.5f), lights, null), lights, ex,
                Progress.NONE, () -> false);
        assertEquals(0, m.confidence()[1]);
        assertEquals(1, m.normals().z(1, 0), 1e-6);
        assertTrue(m.normals().z(0, 0) < 0.9);
    }

    @Test
    void bad_light_sets_are_refused() {
        assertThrows(IllegalArgumentException.class, () -> LightSet.of(ring(30).subList(0, 2)));
        List<double[]> coplanar = List.of(new double[] {1, 0, 0}, new double[] {0, 0, 1}, new double[] {0.6, 0, 0.8}, new double[] {-1, 0, 0.1});
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> LightSet.of(coplanar));
        assertTrue(e.getMessage().contains("one plane"), e.getMessage());
        List<double[]> zero = new ArrayList<>(ring(30));
        zero.set(2, new double[] {0, 0, 0});
        assertTrue(assertThrows(IllegalArgumentException.class, () -> LightSet.of(zero)).getMessage().contains("light 3"));
    }

    @Test
    void cancelling_stops_between_photos() {
        LightSet lights = LightSet.of(ring(20, 45, 60));
        int[] asked = {0};
        assertThrows(java.util.concurrent.CancellationException.class, () -> PhotometricFit.fit(
                new Synthetic(3, 3, uniform(9, 0, 0), colour(9, 0.5f, 0.5f, 0.5f), lights, null), lights, null, Progress.NONE, () -> ++asked[0] > 5));
        assertEquals(6, asked[0]);
    }
}
