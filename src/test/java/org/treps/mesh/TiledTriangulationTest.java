package org.treps.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.treps.model.HeightMap;

/** The tiled run (the default, no cap) against the global one: both within the bound, similar counts, seams shared edge for edge. */
class TiledTriangulationTest {
    /** Gentle waves plus seeded grain: a dome alone would leave most seams straight. */
    static HeightMap grainyDome(int w, int h, long seed) {
        HeightMap m = GreedyTriangulatorTest.dome(w, h);
        java.util.Random rnd = new java.util.Random(seed);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) m.set(x, y, (float) (0.8 * m.get(x, y) + 0.1 * Math.sin(x * 0.11 + y * 0.07) + 0.01 * rnd.nextFloat()));
        return m;
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.02, 0.005, 0.001})
    void a_tiled_mesh_keeps_the_bound_and_the_count_of_the_global_one(double e) {
        HeightMap map = grainyDome(240, 180, 3);
        TopSurface tiled = TiledTriangulation.triangulate(map, e, 4, 3);
        TopSurface global = GreedyTriangulator.triangulateInOneRun(map, e, Integer.MAX_VALUE);
        for (TopSurface s : new TopSurface[] {tiled, global}) {
            double worst = SurfaceChecks.maxErrorAtPixelCentres(map, s.x(), s.y(), SurfaceChecks.toDouble(s.z()), s.triangles());
            assertThat(worst).as("every pixel centre covered and within the bound").isLessThanOrEqualTo(e + 1e-6);
            assertThat(s.maxError()).isLessThanOrEqualTo(e);
        }
        // measured: -12 % at 0.02 (greedy is not optimal, and the seams' 1-D pass is cheaper than greedy there), -1 % at 0.005 and 0.001
        assertThat((double) tiled.triangleCount()).as("tiles cost few extra triangles")
                .isBetween(0.85 * global.triangleCount(), 1.08 * global.triangleCount());
        assertClosedFan(tiled);
    }

    @Test void seams_are_shared_edge_for_edge_and_the_mesh_has_no_t_junctions() {
        HeightMap map = GreedyTriangulatorTest.noise(97, 61, 4);
        TopSurface s = TiledTriangulation.triangulate(map, 0.05, 3, 2);
        assertClosedFan(s);
        double worst = SurfaceChecks.maxErrorAtPixelCentres(map, s.x(), s.y(), SurfaceChecks.toDouble(s.z()), s.triangles());
        assertThat(worst).isLessThanOrEqualTo(0.05 + 1e-6);
    }

    @Test void the_tiled_mesh_is_the_same_every_run() {
        HeightMap map = grainyDome(640, 520, 8);   // past CUT_FROM: the default run is tiled, 10 x 8
        TopSurface a = GreedyTriangulator.triangulate(map, 0.02, Integer.MAX_VALUE);
        assertClosedFan(a);
        assertThat(SurfaceChecks.maxErrorAtPixelCentres(map, a.x(), a.y(), SurfaceChecks.toDouble(a.z()), a.triangles())).isLessThanOrEqualTo(0.02 + 1e-6);
        for (int run = 0; run < 3; run++) {
            TopSurface b = GreedyTriangulator.triangulate(map, 0.02, Integer.MAX_VALUE);
            assertThat(b.triangles()).isEqualTo(a.triangles());
            assertThat(b.x()).isEqualTo(a.x());
            assertThat(b.y()).isEqualTo(a.y());
        }
    }

    @Test void a_flat_map_is_one_cell_of_two_triangles_at_any_size_and_two_a_tile_when_tiles_may_not_merge() {
        HeightMap flat = new HeightMap(1100, 700);   // past CUT_FROM: 17 x 10 tiles, which all merge
        TopSurface s = GreedyTriangulator.triangulate(flat, 0.005, Integer.MAX_VALUE);
        assertThat(s.triangleCount()).isEqualTo(2);
        assertClosedFan(s);
        TopSurface tiles = TiledTriangulation.triangulate(new HeightMap(300, 200), 0.005, 3, 2, -1);
        assertThat(tiles.triangleCount()).isEqualTo(12);
        assertClosedFan(tiles);
    }

    /**
     * Broad bumps: every 64 px tile is nearly a plane, so fixed tiles cost their minimum of two triangles
     * each plus the seams' points (1.25x the global run here, 2.2x at 4096²); cells sized by content must stay
     * within 1.1x of the global run, keep the bound at every pixel centre, and close.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0.02, 0.005})
    void smooth_relief_stays_within_a_tenth_of_the_global_runs_triangles(double e) {
        HeightMap map = org.treps.bench.mesh.SmoothBumps.of(1024, 1024, 7);
        TopSurface cells = GreedyTriangulator.triangulate(map, e, Integer.MAX_VALUE);
        TopSurface global = GreedyTriangulator.triangulateInOneRun(map, e, Integer.MAX_VALUE);
        assertThat((double) cells.triangleCount()).as("cells %d against the global run's %d", cells.triangleCount(), global.triangleCount())
                .isLessThanOrEqualTo(1.1 * global.triangleCount());
        assertThat(SurfaceChecks.maxErrorAtPixelCentres(map, cells.x(), cells.y(), SurfaceChecks.toDouble(cells.z()), cells.triangles()))
                .as("every pixel centre covered and within the bound").isLessThanOrEqualTo(e + 1e-6);
        assertThat(cells.maxError()).isLessThanOrEqualTo(e);
        assertClosedFan(cells);
        if (e == 0.02) {
            TopSurface tiles = TiledTriangulation.triangulate(map, e, 16, 16, -1);
            assertThat((double) tiles.triangleCount()).as("the map is one that fixed tiles fail").isGreaterThan(1.1 * global.triangleCount());
        }
    }

    /** Flat paint on the left, noise on the right: large cells meet single tiles, whose corners cut the large cells' sides. */
    @Test void cells_of_different_sizes_share_their_sides_edge_for_edge() {
        HeightMap map = GreedyTriangulatorTest.noise(600, 520, 11);
        for (int y = 0; y < 520; y++)
            for (int x = 0; x < 600; x++) if (x < 330 || y > 400) map.set(x, y, 0.25f + 0.0002f * x);
        TopSurface s = TiledTriangulation.triangulate(map, 0.05, 9, 8);
        assertClosedFan(s);
        assertThat(SurfaceChecks.maxErrorAtPixelCentres(map, s.x(), s.y(), SurfaceChecks.toDouble(s.z()), s.triangles())).isLessThanOrEqualTo(0.05 + 1e-6);
        TopSurface tiles = TiledTriangulation.triangulate(map, 0.05, 9, 8, -1);
        assertThat(s.triangleCount()).as("the flat part merged").isLessThan(tiles.triangleCount());
    }

    /**
     * Every vertex appears once (seam vertices merged by coordinates already), every interior edge is used
     * once each way, and the edges used one way only are the canvas border's: a T-junction on a seam would
     * leave a one-way edge inside the canvas. The triangles also cover the canvas's area exactly.
     */
    static void assertClosedFan(TopSurface s) {
        Map<Long, Integer> edges = new HashMap<>();
        Map<String, Integer> seen = new HashMap<>();
        for (int v = 0; v < s.vertexCount(); v++)
            assertThat(seen.put(s.x()[v] + "," + s.y()[v], v)).as("vertex %d is unique", v).isNull();
        int[] t = s.triangles();
        double area = 0;
        for (int i = 0; i < t.length; i += 3) {
            int a = t[i], b = t[i + 1], c = t[i + 2];
            double twice = (s.x()[b] - s.x()[a]) * (s.y()[c] - s.y()[a]) - (s.x()[c] - s.x()[a]) * (s.y()[b] - s.y()[a]);
            assertThat(twice).as("triangle %d counter-clockwise", i / 3).isGreaterThan(0);
            area += twice / 2;
            for (int k = 0; k < 3; k++) {
                long key = ((long) t[i + k] << 32) | t[i + (k + 1) % 3];
                assertThat(edges.merge(key, 1, Integer::sum)).as("edge used once each way").isEqualTo(1);
            }
        }
        assertThat(area).isCloseTo((double) s.width() * s.height(), org.assertj.core.data.Offset.offset(1e-6));
        for (long key : edges.keySet()) {
            int a = (int) (key >>> 32), b = (int) key;
            if (edges.containsKey(((long) b << 32) | a)) continue;
            boolean border = (s.x()[a] == 0 && s.x()[b] == 0) || (s.x()[a] == s.width() && s.x()[b] == s.width())
                    || (s.y()[a] == 0 && s.y()[b] == 0) || (s.y()[a] == s.height() && s.y()[b] == s.height());
            assertThat(border).as("one-way edge %d-%d (%s,%s to %s,%s) lies on the canvas border", a, b, s.x()[a], s.y()[a], s.x()[b], s.y()[b]).isTrue();
        }
    }
}
