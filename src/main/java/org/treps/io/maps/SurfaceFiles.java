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
        HeightMapFiles.write(surface.heightMap(), height, bits, inputs);
        NormalMapFiles.write(surface.normalMap(), normal, convention, bits, inputs);
        return List.of(height, normal);
    }
}
