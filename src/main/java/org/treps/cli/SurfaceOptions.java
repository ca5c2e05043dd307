package org.treps.cli;

import java.nio.file.Path;
import org.treps.compose.BuildOptions;
import org.treps.filters.FilterChain;
import org.treps.io.PaintingFiles;
import org.treps.model.Painting;
import org.treps.model.YAxis;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.HeightMap;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** What render, view and kiosk light: a PAINTING built with --chain, or a ready --colour and --normal pair. */
final class SurfaceOptions {
    @Parameters(index = "0", arity = "0..1", paramLabel = "PAINTING",
            description = "A painting to build the surface from: stroke-painting folder, its painting.xml, or an image (or give --colour and --normal).")
    Path painting;

    @Option(names = "--colour", paramLabel = "C.png", description = "Colour image.")
    Path colour;

    @Option(names = "--normal", paramLabel = "N.png", description = "Normal map (RGB = (n+1)/2, green up; 8 or 16 bits), same size as the colour image.")
    Path normal;

    @Option(names = "--height", paramLabel = "H.png",
            description = "Height map (gray, 8 or 16 bits), same size as the colour image: gives --colour and --normal shadows, occlusion and parallax.")
    Path height;

    @Option(names = "--chain", paramLabel = "standard|simple|fast|complex|FILE.xml", completionCandidates = PresetNames.class,
            description = "The filter chain that builds PAINTING's surface: a preset or a chain file (default: " + PaintingSurfaces.DEFAULT_CHAIN + ").")
    String chain;

    @Option(names = "--colour-mix", paramLabel = "alpha|km",
            description = "Light PAINTING in a colour composited from its strokes (alpha: sRGB over; km: Kubelka-Munk) instead of its painting.png.")
    String colourMix;

    @Option(names = "--ground", paramLabel = "#RRGGBB", description = "The canvas colour under the strokes for --colour-mix (default: #FFFFFF).")
    String ground;

    @CommandLine.Spec(CommandLine.Spec.Target.MIXEE) CommandLine.Model.CommandSpec spec;

    /** The colour image and normal map, read from --colour/--normal or built from PAINTING, with every file they came from (InputFiles). */
    PaintingSurfaces.Surface surface() {
        CommandLine cl = spec.commandLine();
        if (painting != null && (colour != null || normal != null || height != null))
            throw new CommandLine.ParameterException(cl, "give either PAINTING or --colour and --normal (and --height), not both");
        if (painting == null && (colourMix != null || ground != null))
            throw new CommandLine.ParameterException(cl, "--colour-mix and --ground composite the strokes of a PAINTING");
        if (ground != null && colourMix == null) throw new CommandLine.ParameterException(cl, "--ground needs --colour-mix alpha|km");
        if (painting != null) {
            PaintingSurfaces.Surface built = PaintingSurfaces.build(painting, ChainPresets.presetOrFile(chain != null ? chain : PaintingSurfaces.DEFAULT_CHAIN),
                    colourMix == null ? null : ColourChoice.parse(cl, colourMix, ground, null));
            return built.and(InputFiles.of(ChainPresets.fileOf(chain)));
        }
        if (colour == null || normal == null)
            throw new CommandLine.ParameterException(cl, "need PAINTING, or both --colour and --normal");
        if (chain != null)
            throw new CommandLine.ParameterException(cl, "--chain builds the surface of a PAINTING; --colour and --normal are already built");
        RgbaImage c = ImageFiles.read(colour);
        int[] size = ImageFiles.size(normal);
        if (size[0] != c.width() || size[1] != c.height())
            throw new BadInputException(normal, "normal map is " + size[0] + "x" + size[1] + " but the colour image "
                    + colour.getFileName() + " is " + c.width() + "x" + c.height());
        NormalMap n = NormalMapFiles.read(normal, c.width(), c.height(), YAxis.UP);
        HeightMap h = height == null ? null : HeightMapFiles.read(height, c.width(), c.height());
        return new PaintingSurfaces.Surface(c, n, h, null, height == null ? InputFiles.of(colour, normal) : InputFiles.of(colour, normal, height));
    }

    /**
     * For a live view: the PAINTING opened but not built, its chain and colour choice; usage errors as
     * {@link #surface()} has them, and PAINTING is required.
     */
    LiveStart live() {
        CommandLine cl = spec.commandLine();
        if (painting == null || colour != null || normal != null)
            throw new CommandLine.ParameterException(cl, "--live builds a PAINTING while it shows it; give a PAINTING, not --colour and --normal");
        if (ground != null && colourMix == null) throw new CommandLine.ParameterException(cl, "--ground needs --colour-mix alpha|km");
        BuildOptions.Colour mix = colourMix == null ? null : ColourChoice.parse(cl, colourMix, ground, null);
        FilterChain c = ChainPresets.presetOrFile(chain != null ? chain : PaintingSurfaces.DEFAULT_CHAIN);
        return new LiveStart(PaintingFiles.open(painting), c, mix);
    }

    record LiveStart(Painting painting, FilterChain chain, BuildOptions.Colour colour) {}

    /**
     * The files of ready maps (--colour, --normal, --height or null) when that is all these options give, no PAINTING
     * to build: a command may then read them its own way (treps web, band by band); null otherwise, and {@link #surface()} says why.
     */
    Path[] mapFiles() {
        if (painting != null || colour == null || normal == null || chain != null || colourMix != null || ground != null) return null;
        return new Path[] {colour, normal, height};
    }

    /** A short name for a window title. */
    String title() { return (painting != null ? painting : colour != null ? colour : Path.of("canvas")).getFileName().toString(); }
}
