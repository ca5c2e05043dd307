package org.treps.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.model.HeightMap;

class GreedyTriangulatorTest {
    static HeightMap dome(int w, int h) {
        HeightMap m = new HeightMap(w, h);
        double r = 0.45 * Math.min(w, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double dx = x + 0.5 - w / 2.0, dy = y + 0.5 - h / 2.0, d2 = (dx * dx + dy * dy) / (r * r);
                m.set(x, y, d2 < 1 ? (float) Math.sqrt(1 - d2) : 0);
            }
        return m;
    }

    static HeightMap noise(int w, int h, long seed) {
        Random rnd = new Random(seed);
        HeightMap m = new HeightMap(w, h);
        for (int i = 0; i < w * h; i++) m.data()[i] = rnd.nextFloat();
        return m;
    }

    private static double check(HeightMap map, TopSurface s) {
        double area = 0;
        int[] t = s.triangles();
        for (int i = 0; i < t.length; i += 3) {
            double a = (s.x()[t[i + 1]] - s.x()[t[i]]) * (s.y()[t[i + 2]] - s.y()[t[i]]) - (s.x()[t[i + 2]] - s.x()[t[i]]) * (s.y()[t[i + 1]] - s.y()[t[i]]);
            assertThat(a).as("triangle %d is counter-clockwise and not degenerate", i / 3).isGreaterThan(0);
            area += a / 2;
        }
        assertThat(area).as("the triangles tile the canvas").isCloseTo((double) map.width() * map.height(), org.assertj.core.data.Offset.offset(1e-6));
        double e = SurfaceChecks.maxErrorAtPixelCentres(map, s.x(), s.y(), SurfaceChecks.toDouble(s.z()), t);
        assertThat(e).as("every pixel centre lies in a triangle").isNotNaN();
        return e;
    }

    @Test void a_flat_map_is_two_triangles() {
        TopSurface s = GreedyTriangulator.triangulate(new HeightMap(300, 200), 0.005, Integer.MAX_VALUE);
        assertThat(s.triangleCount()).isEqualTo(2);
        assertThat(check(new HeightMap(300, 200), s)).isZero();
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.05, 0.01, 0.005, 0.001})
    void a_dome_keeps_the_bound_with_far_fewer_triangles_than_a_grid(double e) {
        HeightMap map = dome(160, 120);
        TopSurface s = GreedyTriangulator.triangulate(map, e, Integer.MAX_VALUE);
        assertThat(check(map, s)).isLessThanOrEqualTo(e + 1e-6);
        assertThat(s.maxError()).isLessThanOrEqualTo(e);
        // the rim of a hemisphere is steep, so the finest bound needs more; still a fraction of the grid's 2 w h
        assertThat(s.triangleCount()).isLessThan(2 * 160 * 120 / (e >= 0.005 ? 10 : 3));
    }

    @Test void error_zero_reproduces_every_pixel_centre_of_noise() {
        HeightMap map = noise(23, 17, 5);
        TopSurface s = GreedyTriangulator.triangulate(map, 0, Integer.MAX_VALUE);
        assertThat(check(map, s)).isLessThan(1e-6);
        assertThat(s.maxError()).isZero();
    }

    @Test void the_triangle_cap_stops_insertion_first() {
        HeightMap map = noise(64, 48, 9);
        TopSurface s = GreedyTriangulator.triangulate(map, 0.001, 500);
        assertThat(s.triangleCount()).isLessThanOrEqualTo(500).isGreaterThan(490);
        assertThat(s.maxError()).isGreaterThan(0.001);
        check(map, s);
    }

    /** A worker's arrays carry nothing from one cell to the next: each cell comes out as from a fresh triangulator. */
    @Test void a_reused_triangulator_gives_each_cell_what_a_fresh_one_gives() {
        HeightNodes nodes = new HeightNodes(noise(90, 70, 11));
        int[][] none = {{}, {}, {}, {}};
        int[][] cells = {{0, 0, 91, 71}, {10, 20, 30, 35}, {40, 5, 91, 60}, {0, 0, 91, 71}};
        GreedyTriangulator worker = new GreedyTriangulator(nodes, 0.02);
        for (int[] c : cells) {
            TopSurface reused = worker.cell(c[0], c[1], c[2], c[3], none);
            TopSurface fresh = new GreedyTriangulator(nodes, 0.02).cell(c[0], c[1], c[2], c[3], none);
            assertThat(reused.triangles()).isEqualTo(fresh.triangles());
            assertThat(reused.x()).isEqualTo(fresh.x());
            assertThat(reused.y()).isEqualTo(fresh.y());
            assertThat(reused.z()).isEqualTo(fresh.z());
            assertThat(reused.maxError()).isEqualTo(fresh.maxError());
            assertThat(reused.triangleCount()).isGreaterThan(100);
        }
    }

    /** The multiplication that stands in for e / 3 in the half-edge arithmetic, over the whole int range it meets. */
    @Test void a_half_edges_triangle_is_its_index_over_three() {
        for (int e = 0; e < 3_000_000; e++) assertThat(GreedyTriangulator.triangleOf(e)).isEqualTo(e / 3);
        for (int e = Integer.MAX_VALUE; e > Integer.MAX_VALUE - 3_000_000; e--) assertThat(GreedyTriangulator.triangleOf(e)).isEqualTo(e / 3);
        java.util.Random rnd = new java.util.Random(41);
        for (int k = 0; k < 1_000_000; k++) {
            int e = rnd.nextInt(Integer.MAX_VALUE);
            assertThat(GreedyTriangulator.triangleOf(e)).isEqualTo(e / 3);
        }
    }

    @Test void one_pixel_and_one_row_maps_work() {
        HeightMap one = new HeightMap(1, 1, new float[] {0.7f});
        assertThat(check(one, GreedyTriangulator.triangulate(one, 0, 100))).isLessThan(1e-6);
        HeightMap row = noise(40, 1, 3);
        assertThat(check(row, GreedyTriangulator.triangulate(row, 0, 10_000))).isLessThan(1e-6);
    }
}
