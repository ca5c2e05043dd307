package org.treps.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.treps.model.HeightMap;

/** {@link PlaneScan}'s sliced row walk against visiting every node of the map with exact tests. */
class PlaneScanTest {
    /** Every node (i, j), row order, exact closed-triangle test, corners skipped: the largest |z - plane|. */
    private static double[] naive(HeightNodes n, double[] x, double[] y, double[] z) {
        return naive(n, x, y, z, 0, 0, n.columns() - 1, n.rows() - 1);
    }

    /** As above, over the nodes of the rectangle (iMin, jMin)..(iMax, jMax) alone. */
    private static double[] naive(HeightNodes n, double[] x, double[] y, double[] z, int iMin, int jMin, int iMax, int jMax) {
        double det = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        double best = -1;
        int node = -1;
        for (int j = jMin; j <= jMax; j++)
            for (int i = iMin; i <= iMax; i++) {
                double px = n.x(i), py = n.y(j);
                boolean in = true, corner = false;
                for (int k = 0; k < 3; k++) {
                    int l = (k + 1) % 3;
                    in &= (x[l] - x[k]) * (py - y[k]) - (y[l] - y[k]) * (px - x[k]) >= 0;
                    corner |= x[k] == px && y[k] == py;
                }
                if (!in || corner) continue;
                // barycentric weights: a different sum from PlaneScan's, so the error agrees only to rounding
                double l1 = ((x[2] - x[1]) * (py - y[1]) - (y[2] - y[1]) * (px - x[1])) / det;
                double l2 = ((x[0] - x[2]) * (py - y[2]) - (y[0] - y[2]) * (px - x[2])) / det;
                double e = Math.abs(n.z(i, j) - (l1 * z[0] + l2 * z[1] + (1 - l1 - l2) * z[2]));
                if (e > best) {
                    best = e;
                    node = j * n.columns() + i;
                }
            }
        return new double[] {node, node < 0 ? 0 : best};
    }

    @Test void finds_the_same_node_as_visiting_every_node() {
        Random rnd = new Random(17);
        int w = 37, h = 29;
        HeightMap map = new HeightMap(w, h);
        for (int i = 0; i < w * h; i++) map.data()[i] = rnd.nextFloat();
        HeightNodes n = new HeightNodes(map);
        PlaneScan scan = new PlaneScan(n);
        int checked = 0;
        while (checked < 3000) {
            double[] x = new double[3], y = new double[3], z = new double[3];
            for (int k = 0; k < 3; k++) {
                // corners on nodes, often on the canvas edge and on shared rows, so horizontal edges and edge columns are covered
                int i = rnd.nextInt(4) == 0 ? (rnd.nextBoolean() ? 0 : w + 1) : rnd.nextInt(w + 2);
                int j = rnd.nextInt(4) == 0 ? (rnd.nextBoolean() ? 0 : h + 1) : rnd.nextInt(h + 2);
                x[k] = n.x(i);
                y[k] = n.y(j);
                z[k] = n.z(i, j);
            }
            double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
            if (area == 0) continue;
            if (area < 0) {
                double s = x[1]; x[1] = x[2]; x[2] = s;
                s = y[1]; y[1] = y[2]; y[2] = s;
                s = z[1]; z[1] = z[2]; z[2] = s;
            }
            scan.measure(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
            double[] expected = naive(n, x, y, z);
            String what = String.format("triangle %d at (%s, %s) (%s, %s) (%s, %s): error %s, expected %s", checked, x[0], y[0], x[1], y[1], x[2], y[2], scan.error, expected[1]);
            assertThat(scan.node).as(what).isEqualTo((int) expected[0]);
            assertThat(scan.error).as(what).isCloseTo(expected[1], org.assertj.core.data.Offset.offset(1e-9));
            checked++;
        }
    }

    /**
     * The triangles of a finished mesh: corners a few nodes apart (level and steep edges, corners alone on their rows,
     * canvas-edge nodes half a pixel from the next), measured inside a cell's rectangle as the tiled run does.
     */
    @Test void small_triangles_in_a_cell_rectangle_find_the_same_node_as_visiting_every_node() {
        smallTriangles(false);
    }

    /** A NaN height is never the farthest node, as no comparison takes it (the scan's branch-free maximum compares bits). */
    @Test void nan_heights_are_passed_over_as_comparisons_pass_them() {
        smallTriangles(true);
    }

    private static void smallTriangles(boolean someNaN) {
        Random rnd = new Random(23);
        int w = 20, h = 15;
        HeightMap map = new HeightMap(w, h);
        for (int i = 0; i < w * h; i++) map.data()[i] = someNaN && rnd.nextInt(8) == 0 ? Float.NaN : rnd.nextFloat();
        HeightNodes n = new HeightNodes(map);
        int checked = 0, found = 0;
        while (checked < 20000) {
            int iMin = rnd.nextInt(4), jMin = rnd.nextInt(4), iMax = w + 1 - rnd.nextInt(4), jMax = h + 1 - rnd.nextInt(4);
            PlaneScan scan = new PlaneScan(n, iMin, jMin, iMax, jMax);
            int ci = rnd.nextInt(w + 2), cj = rnd.nextInt(h + 2);
            double[] x = new double[3], y = new double[3], z = new double[3];
            for (int k = 0; k < 3; k++) {
                int i = Math.max(0, Math.min(w + 1, ci + rnd.nextInt(7) - 3)), j = Math.max(0, Math.min(h + 1, cj + rnd.nextInt(7) - 3));
                x[k] = n.x(i);
                y[k] = n.y(j);
                z[k] = n.z(i, j);
            }
            double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
            if (area == 0) continue;
            if (area < 0) {
                double s = x[1]; x[1] = x[2]; x[2] = s;
                s = y[1]; y[1] = y[2]; y[2] = s;
                s = z[1]; z[1] = z[2]; z[2] = s;
            }
            scan.measure(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
            double[] expected = naive(n, x, y, z, iMin, jMin, iMax, jMax);
            String what = String.format("triangle %d at (%s, %s) (%s, %s) (%s, %s) in (%d, %d)..(%d, %d)", checked, x[0], y[0], x[1], y[1], x[2], y[2], iMin, jMin, iMax, jMax);
            assertThat(scan.node).as(what).isEqualTo((int) expected[0]);
            assertThat(scan.error).as(what).isCloseTo(expected[1], org.assertj.core.data.Offset.offset(1e-9));
            if (scan.node >= 0) found++;
            checked++;
        }
        assertThat(found).as("many of them hold a node besides their corners").isGreaterThan(checked / 4);
    }

    /** The spans from the slopes alone against the same spans with their end nodes tested exactly (what maps past 2^20 nodes a side get). */
    @Test void exact_end_tests_change_no_result() {
        Random rnd = new Random(29);
        int w = 61, h = 47;
        HeightMap map = new HeightMap(w, h);
        for (int i = 0; i < w * h; i++) map.data()[i] = rnd.nextFloat();
        HeightNodes n = new HeightNodes(map);
        PlaneScan fast = new PlaneScan(n), exact = new PlaneScan(n, 0, 0, w + 1, h + 1, true);
        for (int checked = 0; checked < 20000; ) {
            double[] x = new double[3], y = new double[3], z = new double[3];
            int reach = rnd.nextBoolean() ? 4 : w + 2;
            int ci = rnd.nextInt(w + 2), cj = rnd.nextInt(h + 2);
            for (int k = 0; k < 3; k++) {
                int i = Math.floorMod(ci + rnd.nextInt(reach), w + 2), j = Math.floorMod(cj + rnd.nextInt(reach), h + 2);
                x[k] = n.x(i);
                y[k] = n.y(j);
                z[k] = n.z(i, j);
            }
            double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
            if (area == 0) continue;
            int b = area > 0 ? 1 : 2, c = area > 0 ? 2 : 1;
            fast.measure(x[0], y[0], z[0], x[b], y[b], z[b], x[c], y[c], z[c]);
            exact.measure(x[0], y[0], z[0], x[b], y[b], z[b], x[c], y[c], z[c]);
            assertThat(fast.node).as("triangle %d", checked).isEqualTo(exact.node);
            assertThat(fast.error).as("triangle %d", checked).isEqualTo(exact.error);
            checked++;
        }
    }

    @Test void a_triangle_holding_only_its_corners_has_no_node() {
        HeightNodes n = new HeightNodes(new HeightMap(4, 4));
        PlaneScan scan = new PlaneScan(n);
        // corners at nodes (1, 1), (2, 1), (1, 2): the half-pixel grid puts no other node inside
        scan.measure(0.5, 0.5, 0, 1.5, 0.5, 0, 0.5, 1.5, 0);
        assertThat(scan.node).isEqualTo(-1);
        assertThat(scan.error).isZero();
    }
}
