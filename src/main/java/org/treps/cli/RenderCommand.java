package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.filters.NormalMapFilter.YAxis;
import org.treps.io.ImageFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.render.LightOptions;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code treps render}: a lit image of the canvas through OSMesa, with no X server. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Render the lit canvas headless (OSMesa) to a PNG.")
final class RenderCommand implements Callable<Integer> {
    @Parameters(index = "0", arity = "0..1", paramLabel = "PAINTING", description = "A painting to build the surface from (or give --colour and --normal).")
    Path painting;

    @Option(names = "--colour", paramLabel = "C.png", description = "Colour image.")
    Path colour;

    @Option(names = "--normal", paramLabel = "N.png", description = "Normal map (RGB = (n+1)/2, green up), same size as the colour image.")
    Path normal;

    @Option(names = "--size", paramLabel = "WxH", description = "Output size (default: the colour image's size).")
    String size;

    @Option(names = "--out", required = true, paramLabel = "OUT.png", description = "Where to write the image.")
    Path out;

    @Mixin LightingMixin light;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() {
        PaintingSurfaces.Surface surface = surface(painting, colour, normal, spec.commandLine());
        int[] wh = size == null ? new int[] {surface.colour().width(), surface.colour().height()} : LightOptions.size(size);
        var shading = light.shading();
        var lighting = light.lighting();
        RgbaImage image;
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(surface.colour(), surface.normals(),
                     notice -> spec.commandLine().getErr().println("treps: " + notice))) {
            image = renderer.render(textures, shading, lighting, wh[0], wh[1]);
        }
        ImageFiles.writePng(image, out, painting, colour, normal);
        return Main.OK;
    }

    /** The maps from --colour/--normal, or built from PAINTING; shared with view and kiosk. */
    static PaintingSurfaces.Surface surface(Path painting, Path colour, Path normal, CommandLine cl) {
        if (painting != null && (colour != null || normal != null))
            throw new CommandLine.ParameterException(cl, "give either PAINTING or --colour and --normal, not both");
        if (painting != null) return PaintingSurfaces.build(painting, cl);
        if (colour == null || normal == null)
            throw new CommandLine.ParameterException(cl, "need PAINTING, or both --colour and --normal");
        RgbaImage c = ImageFiles.read(colour);
        int[] size = ImageFiles.size(normal);
        if (size[0] != c.width() || size[1] != c.height())
            throw new BadInputException(normal, "normal map is " + size[0] + "x" + size[1] + " but the colour image "
                    + colour.getFileName() + " is " + c.width() + "x" + c.height());
        NormalMap n = NormalMapFiles.read(normal, c.width(), c.height(), YAxis.UP);
        return new PaintingSurfaces.Surface(c, n);
    }
}
