package org.treps.mesh;

import java.lang.management.ManagementFactory;
import java.util.Locale;
import org.treps.bench.mesh.MeshBenchmark;
import org.treps.model.HeightMap;

/**
 * The triangle counts of docs/performance.md, "Cells sized by content": for each map of {@link MeshBenchmark}
 * and each error, one global greedy run, the 64 px tiles each on their own (as before cells), and the cells
 * {@code treps mesh} uses now, with the process's CPU time of each (one warm-up call first). Not a test: run
 * {@code mvn -o -q test-compile} and then
 * {@code java -cp "target/classes:target/test-classes:target/lib/*" org.treps.mesh.CellCounts [--budgets=16,64,128] [MAP...]};
 * with {@code --budgets} it also prints the cells' count and CPU time for each of those budgets (the choice of
 * {@link TiledTriangulation#CELL_TRIANGLES}).
 */
public final class CellCounts {
    private static final com.sun.management.OperatingSystemMXBean OS =
            (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();

    private CellCounts() {}

    public static void main(String[] args) {
        double[] budgets = {};
        if (args.length > 0 && args[0].startsWith("--budgets=")) {
            budgets = java.util.Arrays.stream(args[0].substring("--budgets=".length()).split(",")).mapToDouble(Double::parseDouble).toArray();
            args = java.util.Arrays.copyOfRange(args, 1, args.length);
        }
        String[] maps = args.length > 0 ? args : new String[] {"sample", "relief4096", "bumps4096"};
        System.out.println("load " + load());
        for (String name : maps) {
            HeightMap map = MeshBenchmark.heightMap(name);
            int tx = TiledTriangulation.tiles(map.width()), ty = TiledTriangulation.tiles(map.height());
            TiledTriangulation.triangulate(map, 0.005, tx, ty);   // warm-up
            for (double e : new double[] {0.02, 0.005, 0.001}) {
                long c0 = OS.getProcessCpuTime();
                int global = GreedyTriangulator.triangulateInOneRun(map, e, Integer.MAX_VALUE).triangleCount();
                long c1 = OS.getProcessCpuTime();
                int tiles = TiledTriangulation.triangulate(map, e, tx, ty, -1).triangleCount();
                long c2 = OS.getProcessCpuTime();
                int cells = TiledTriangulation.triangulate(map, e, tx, ty).triangleCount();
                long c3 = OS.getProcessCpuTime();
                System.out.printf(Locale.ROOT, "%-10s E %-5s global %,9d (%4d ms CPU) | tiles %,9d %.3fx (%4d ms) | cells %,9d %.3fx (%4d ms)%n",
                        name, e, global, (c1 - c0) / 1_000_000, tiles, (double) tiles / global, (c2 - c1) / 1_000_000,
                        cells, (double) cells / global, (c3 - c2) / 1_000_000);
                for (double b : budgets) {
                    long c4 = OS.getProcessCpuTime();
                    int n = TiledTriangulation.triangulate(map, e, tx, ty, b).triangleCount();
                    System.out.printf(Locale.ROOT, "%-10s E %-5s budget %6.0f: cells %,9d %.3fx (%4d ms)%n", name, e, b, n, (double) n / global,
                            (OS.getProcessCpuTime() - c4) / 1_000_000);
                }
            }
            planeFits(name, map, 0.005);
        }
        System.out.println("load " + load());
    }

    /** How many groups of g x g tiles lie within E of the two triangles over their corners: what a plane-fit quadtree could merge. */
    private static void planeFits(String name, HeightMap map, double e) {
        HeightNodes nodes = new HeightNodes(map);
        int[] xs = TiledTriangulation.cuts(map.width(), TiledTriangulation.tiles(map.width()));
        int[] ys = TiledTriangulation.cuts(map.height(), TiledTriangulation.tiles(map.height()));
        StringBuilder line = new StringBuilder(name + " E " + e + ", groups within E of two triangles:");
        for (int g = 1; g <= 8; g *= 2) {
            int fit = 0, all = 0;
            for (int l = 0; l + g < ys.length; l += g)
                for (int k = 0; k + g < xs.length; k += g) {
                    all++;
                    if (CellLayout.fitError(nodes, xs[k], ys[l], xs[k + g], ys[l + g], e) <= e) fit++;
                }
            line.append(String.format(Locale.ROOT, " %dx%d tiles %d of %d;", g, g, fit, all));
        }
        System.out.println(line);
    }

    private static String load() {
        try {
            return java.nio.file.Files.readString(java.nio.file.Path.of("/proc/loadavg")).trim();
        } catch (java.io.IOException e) {
            return "unknown";
        }
    }
}
