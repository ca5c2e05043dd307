package org.treps.filters;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.filters.NormalMapFilter.Method;
import org.treps.model.YAxis;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;

class NormalMapFilterTest extends FilterContract {
    @Override List<Filter> filters() {
        List<Filter> out = new ArrayList<>();
        for (Method m : Method.values())
            for (Edges e : Edges.values()) out.add(new NormalMapFilter(m, 8, e, YAxis.UP));
        out.add(new NormalMapFilter(Method.FOUR_CROSS, 250, Edges.CLAMP, YAxis.DOWN));
        return out;
    }

    @Test
    void flat_gives_exactly_0_0_1() {
        for (Filter f : filters()) {
            NormalMap n = ((NormalMapFilter) f).normals(TestFields.constant(7, 5, 0.42f));
            assertThat(n).as(f.toString()).isEqualTo(NormalMap.flat(7, 5));
        }
    }

    @Test
    void plane_of_slope_s_gives_the_analytic_normal() {
        // z = strength * h with h = a x + b * (rows upwards): normal ~ (-strength a, -strength b, 1)
        int w = 10, h = 9;
        double a = 0.02, b = -0.035, strength = 6;
        HeightMap in = new HeightMap(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) in.set(x, y, (float) (0.5 + a * x + b * (h - 1 - y)));
        double nx = -strength * a, ny = -strength * b, len = Math.sqrt(nx * nx + ny * ny + 1);
        for (Method m : Method.values()) {
            NormalMap n = new NormalMapFilter(m, strength, Edges.CLAMP, YAxis.UP).normals(in);
            for (int y = 1; y < h - 1; y++)
                for (int x = 1; x < w - 1; x++) {
                    assertThat((double) n.x(x, y)).as(m + " x").isCloseTo(nx / len, within(1e-5));
                    assertThat((double) n.y(x, y)).as(m + " y").isCloseTo(ny / len, within(1e-5));
                    assertThat((double) n.z(x, y)).as(m + " z").isCloseTo(1 / len, within(1e-5));
                }
        }
    }

    @Test
    void hemisphere_gives_the_sphere_normals_within_two_degrees() {
        int size = 81;
        double c = 40, radius = 36;
        HeightMap in = new HeightMap(size, size);
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                double dx = x - c, dy = c - y, r2 = radius * radius - dx * dx - dy * dy;
                in.set(x, y, (float) (r2 > 0 ? Math.sqrt(r2) / radius : 0));
            }
        for (Method m : Method.values()) {
            NormalMap n = new NormalMapFilter(m, radius, Edges.CLAMP, YAxis.UP).normals(in);
            double worst = 0;
            for (int y = 0; y < size; y++)
                for (int x = 0; x < size; x++) {
                    double dx = x - c, dy = c - y;
                    if (Math.hypot(dx, dy) > 0.7 * radius) continue;
                    double z = Math.sqrt(radius * radius - dx * dx - dy * dy);
                    double dot = (n.x(x, y) * dx + n.y(x, y) * dy + n.z(x, y) * z) / radius;
                    worst = Math.max(worst, Math.toDegrees(Math.acos(Math.min(1, dot))));
                }
            assertThat(worst).as(m + " worst angle in degrees").isLessThan(2.0);
        }
    }

    @Test
    void closed_form_equals_the_literal_four_cross_products_of_algorithm_4_1() {
        HeightMap in = TestFields.randomHeight(12, 9, 21);
        double s = 5;
        NormalMap n = new NormalMapFilter(Method.FOUR_CROSS, s, Edges.CLAMP, YAxis.UP).normals(in);
        for (int y = 0; y < 9; y++)
            for (int x = 0; x < 12; x++) {
                double z = s * in.get(x, y);
                // vectors from the pixel to its neighbours above (+y), right, below, left
                double[] top = {0, 1, s * in.get(x, BlurTest.clamp(y - 1, 9)) - z};
                double[] right = {1, 0, s * in.get(BlurTest.clamp(x + 1, 12), y) - z};
                double[] bottom = {0, -1, s * in.get(x, BlurTest.clamp(y + 1, 9)) - z};
                double[] left = {-1, 0, s * in.get(BlurTest.clamp(x - 1, 12), y) - z};
                double[] sum = add(add(cross(right, top), cross(top, left)), add(cross(left, bottom), cross(bottom, right)));
                double len = Math.sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
                assertThat((double) n.x(x, y)).isCloseTo(sum[0] / len, within(1e-6));
                assertThat((double) n.y(x, y)).isCloseTo(sum[1] / len, within(1e-6));
                assertThat((double) n.z(x, y)).isCloseTo(sum[2] / len, within(1e-6));
            }
    }

    @Test
    void wrap_makes_a_periodic_map_tile_seamlessly() {
        int w = 16, h = 4;
        HeightMap in = new HeightMap(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) in.set(x, y, (float) (0.5 + 0.4 * Math.sin(2 * Math.PI * x / w)));
        NormalMap n = new NormalMapFilter(Method.FOUR_CROSS, 4, Edges.WRAP, YAxis.UP).normals(in);
        // at x = 0 the neighbours are x = 15 and x = 1, symmetric around the peak slope: same as x = 8 mirrored
        assertThat(n.x(0, 1)).isCloseTo(-n.x(8, 1), within(1e-6f));
        NormalMap clamped = new NormalMapFilter(Method.FOUR_CROSS, 4, Edges.CLAMP, YAxis.UP).normals(in);
        assertThat(Math.abs(clamped.x(0, 1) + clamped.x(8, 1))).isGreaterThan(1e-3f);
    }

    @Test
    void uphill_towards_the_top_tilts_normals_down() {
        HeightMap in = new HeightMap(3, 3);
        for (int x = 0; x < 3; x++) {
            in.set(x, 0, 1f);
            in.set(x, 1, 0.5f);
        }
        NormalMap n = new NormalMapFilter().normals(in);
        assertThat(n.y(1, 1)).isNegative();
        assertThat(n.x(1, 1)).isZero();
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double[] add(double[] a, double[] b) {
        return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
    }
}
