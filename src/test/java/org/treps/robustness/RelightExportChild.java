package org.treps.robustness;

import java.nio.file.Path;
import java.util.SplittableRandom;
import org.treps.rti.LightDome;
import org.treps.rti.RelightFolder;
import org.treps.rti.RtiBasis;
import org.treps.rti.RtiFit;

/**
 * Child JVM of {@link NoHalfWrittenFolderTest}: writes a Relight folder of an HSH fit (27 planes, 9 JPEGs) of seeded
 * noise, which is slow to compress, so the export takes long enough to be killed in the middle. args: TARGET SIDE.
 */
public final class RelightExportChild {
    private RelightExportChild() {}

    public static void main(String[] args) {
        write(Path.of(args[0]), Integer.parseInt(args[1]), 5);
        System.out.println("exported");
    }

    /** The export the test kills, or (small) the earlier one it must keep whole. */
    static void write(Path target, int side, long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        float[][] planes = new float[27][side * side];
        for (float[] p : planes) for (int i = 0; i < p.length; i++) p[i] = (float) r.nextDouble();
        RtiFit.Result fit = new RtiFit.Result(RtiBasis.HSH, RtiFit.Colour.RGB, side, side, planes);
        new RelightFolder(fit, LightDome.lights(12)).write(target);
    }
}
