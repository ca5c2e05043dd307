package org.treps.robustness;

import java.nio.file.Path;
import java.util.SplittableRandom;
import org.treps.filters.NormalMapFilter;
import org.treps.model.YAxis;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.HeightMap;

/**
 * Child JVM of {@link NoDataLossTest}: exports a large noisy map (slow to compress, so the export takes seconds)
 * over {@code args[1]}. args: height|normal TARGET SIDE.
 */
public final class ExportChild {
    private ExportChild() {}

    public static void main(String[] args) {
        int side = Integer.parseInt(args[2]);
        SplittableRandom r = new SplittableRandom(4);
        float[] h = new float[side * side];
        for (int i = 0; i < h.length; i++) h[i] = (float) r.nextDouble();
        HeightMap map = new HeightMap(side, side, h);
        Path target = Path.of(args[1]);
        if (args[0].equals("height")) HeightMapFiles.write(map, target, 16);
        else NormalMapFiles.write(new NormalMapFilter().normals(map), target, YAxis.UP);
        System.out.println("exported");
    }
}
