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
