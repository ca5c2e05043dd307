package org.treps.io.maps;

import java.nio.file.Path;
import java.util.List;
import org.treps.compose.Surface;
import org.treps.model.YAxis;

/** Writes both maps of a built surface under the names the CLI suggests; for `treps build` and the demo. */
public final class SurfaceFiles {
    private SurfaceFiles() {}

    /**
     * Writes {@code NAME_height.png} and {@code NAME_normal_gl.png} or
     * {@code NAME_normal_dx.png} (in {@code y}, or the surface's own convention when null) into
     * {@code folder}, both with {@code bits} (8 or 16) a channel, atomically, never over one of {@code inputs}.
     *
     * @return the height map's path and the normal map's path
     */
    public static List<Path> write(Surface surface, Path folder, String name, int bits, YAxis y, Path... inputs) {
        YAxis convention = y != null ? y : surface.yAxis();
        Path height = folder.resolve(name + "_height.png");
        Path normal = NormalMapFiles.suggestName(folder.resolve(name), convention);
        // the normal map's PNG is encoded beside the height map's write and put in place after it: the same
        // files and the same first error as one after the other, with both encoders' serial parts overlapped
        PendingNormalMap normalMap = NormalMapFiles.encodeAhead(surface.normalMap(), normal, convention, bits, inputs);
        try {
            HeightMapFiles.write(surface.heightMap(), height, bits, inputs);
        } catch (RuntimeException | Error e) {
            normalMap.discard();
            throw e;
        }
        normalMap.write();
        return List.of(height, normal);
    }
}
