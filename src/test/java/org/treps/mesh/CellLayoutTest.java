package org.treps.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

class CellLayoutTest {
    private static final int[] XS = {0, 65, 129, 194, 258, 323, 385}, YS = {0, 64, 128, 192, 257};

    private static HeightMap map(int w, int h) {
        return new HeightMap(w, h);
    }

    @Test void a_plane_is_fitted_exactly_by_two_triangles() {
        HeightMap m = map(130, 90);
        for (int y = 0; y < 90; y++)
            for (int x = 0; x < 130; x++) m.set(x, y, 0.1f + 0.003f * x + 0.002f * y);
        HeightNodes nodes = new HeightNodes(m);
        // interior nodes only: the canvas-edge nodes repeat the nearest pixel, which bends the plane there
        assertThat(CellLayout.fitError(nodes, 1, 1, 130, 90, 1)).isLessThan(1e-6);
    }

    @Test void a_raised_pixel_inside_a_flat_tile_shows_as_its_height() {
        HeightMap m = map(64, 64);
        m.set(20, 40, 0.4f);
        assertThat(CellLayout.fitError(new HeightNodes(m), 0, 0, 65, 65, 1)).isEqualTo(0.4, org.assertj.core.data.Offset.offset(1e-6));
    }

    /** The row-wise scan against visiting every node with HeightNodes.z, canvas edges included. */
    @Test void the_fit_error_is_that_of_a_plain_walk_over_every_node() {
        HeightMap m = GreedyTriangulatorTest.noise(90, 70, 13);
        HeightNodes nodes = new HeightNodes(m);
        java.util.Random r = new java.util.Random(21);
        for (int k = 0; k < 300; k++) {
            int i0 = r.nextInt(nodes.columns() - 1), j0 = r.nextInt(nodes.rows() - 1);
            int i1 = i0 + 1 + r.nextInt(nodes.columns() - 1 - i0), j1 = j0 + 1 + r.nextInt(nodes.rows() - 1 - j0);
            if (k % 10 == 0) { i0 = 0; i1 = nodes.columns() - 1; }
            assertThat(CellLayout.fitError(nodes, i0, j0, i1, j1, 2)).as("%d,%d to %d,%d", i0, j0, i1, j1)
                    .isCloseTo(plainFitError(nodes, i0, j0, i1, j1), org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    private static double plainFitError(HeightNodes nodes, int i0, int j0, int i1, int j1) {
        double x0 = nodes.x(i0), y0 = nodes.y(j0), dx = nodes.x(i1) - x0, dy = nodes.y(j1) - y0;
        double za = nodes.z(i0, j0), zb = nodes.z(i1, j0), zc = nodes.z(i1, j1), zd = nodes.z(i0, j1), worst = 0;
        for (int j = j0; j <= j1; j++)
            for (int i = i0; i <= i1; i++) {
                double u = (nodes.x(i) - x0) / dx, v = (nodes.y(j) - y0) / dy;
                double fit = u >= v ? za + (zb - za) * u + (zc - zb) * v : za + (zc - zd) * u + (zd - za) * v;
                worst = Math.max(worst, Math.abs(nodes.z(i, j) - fit));
            }
        return worst;
    }

    @Test void the_cells_cover_every_tile_once_and_flat_ones_merge_while_rough_ones_stay() {
        HeightMap m = GreedyTriangulatorTest.noise(384, 256, 2);
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 200; x++) m.set(x, y, 0.3f);   // tiles 0..2 across are flat
        List<CellLayout.Cell> cells = CellLayout.of(new HeightNodes(m), XS, YS, 0.01, 128);
        int[] covered = new int[(XS.length - 1) * (YS.length - 1)];
        boolean merged = false;
        for (CellLayout.Cell c : cells) {
            for (int l = c.l0(); l < c.l1(); l++)
                for (int k = c.k0(); k < c.k1(); k++) covered[k + l * (XS.length - 1)]++;
            boolean rough = c.k1() > 3;
            if (rough) assertThat(c.k1() - c.k0()).as("a rough tile stays alone: %s", c).isEqualTo(1);
            if (rough) assertThat(c.l1() - c.l0()).isEqualTo(1);
            merged |= (c.k1() - c.k0()) * (c.l1() - c.l0()) > 1;
        }
        assertThat(covered).containsOnly(1);
        assertThat(merged).as("flat tiles merged").isTrue();
    }

    @Test void a_flat_map_is_one_cell_and_no_tile_merges_when_the_budget_is_negative() {
        HeightNodes flat = new HeightNodes(map(384, 256));
        assertThat(CellLayout.of(flat, XS, YS, 0.005, 128)).containsExactly(new CellLayout.Cell(0, 0, 6, 4));
        assertThat(CellLayout.of(flat, XS, YS, 0.005, -1)).hasSize(24);
    }

    @Test void error_zero_merges_flat_tiles_only() {
        assertThat(CellLayout.expectedTriangles(0, 0)).isZero();
        assertThat(CellLayout.expectedTriangles(1e-6, 0)).isInfinite();
        assertThat(CellLayout.expectedTriangles(0.01, 0.005)).isEqualTo(4);
    }
}
