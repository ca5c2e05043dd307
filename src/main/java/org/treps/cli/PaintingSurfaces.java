package org.treps.cli;

import java.nio.file.Path;
import org.treps.compose.BuildOptions;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.io.InputFiles;
import org.treps.io.PaintingFiles;
import org.treps.compose.relief.ReliefDepth;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

/** How {@code render}, {@code view} and {@code kiosk} get a lit surface from a PAINTING argument: read it, build it. */
public final class PaintingSurfaces {
    /** The chain used when a command is given a painting and no chain. */
    public static final String DEFAULT_CHAIN = "standard";

    private PaintingSurfaces() {}

    /**
     * The colour image and normal map of {@code painting}, built with {@code chain}; progress on the console.
     *
     * @param colour how to composite the strokes' colours, or null for the painting's own colour image
     */
    static Surface build(Path painting, FilterChain chain, BuildOptions.Colour colour) {
        Painting p = openToBuild(painting);
        try (ConsoleProgress progress = new ConsoleProgress("build " + p.name())) {
            org.treps.compose.Surface built = SurfaceBuilder.build(p, chain, BuildOptions.defaults().withProgress(progress).withColour(colour));
            // a capture's relief stands its measured depth, not the chain's NormalMap strength
            Double depth = p.measured() != null ? p.measured().depthPixels() : ReliefDepth.of(chain);
            return new Surface(colour != null ? built.colour() : p.colour(), built.normalMap(), built.heightMap(), depth, InputFiles.of(p),
                    p.measured() != null);
        }
    }

    /** Opens {@code painting} to build, with a bar over the stroke file's check pass (some 6 s at a million strokes). */
    static Painting openToBuild(Path painting) {
        try (ConsoleProgress progress = new ConsoleProgress("checking " + PaintingFiles.nameOf(painting) + " (bytes)")) {
            return PaintingFiles.openToBuild(painting, progress);
        }
    }

    /**
     * What the renderers light. {@code heights} may be null (maps read without --height); {@code chainDepth} is the
     * chain's NormalMap strength, null when the maps were read from files.
     * @param inputs the files it was read from, which no output may replace
     * @param capture whether the colour is a capture's albedo (photos of it are sRGB of albedo times shading)
     */
    record Surface(RgbaImage colour, NormalMap normals, HeightMap heights, Double chainDepth, InputFiles inputs, boolean capture) {
        Surface(RgbaImage colour, NormalMap normals, HeightMap heights, Double chainDepth, InputFiles inputs) {
            this(colour, normals, heights, chainDepth, inputs, false);
        }

        Surface and(InputFiles more) { return new Surface(colour, normals, heights, chainDepth, inputs.and(more), capture); }
    }
}
