package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code treps render}: a lit image of the canvas through OSMesa, with no X server. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Render the lit canvas headless (OSMesa) to a PNG.")
final class RenderCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--size", paramLabel = "WxH", description = "Output size (default: the colour image's size).")
    String size;

    @Option(names = "--out", required = true, paramLabel = "OUT.png", description = "Where to write the image.")
    Path out;

    @Mixin LightingMixin light;

    @Mixin ReliefOptions relief;

    @Option(names = "--eye", paramLabel = "X,Y,Z",
            description = "Render what an eye at X,Y,Z sees through the frame as a window onto the canvas (parallax): x,y like --light, "
                    + "z its distance in canvas widths. Default: head-on.")
    String eye;

    @Mixin LinearLightOption linearLight;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() {
        PaintingSurfaces.Surface surface = maps.surface();
        surface.inputs().refuse(out);   // before the render, not after
        int[] wh = size == null ? new int[] {surface.colour().width(), surface.colour().height()} : LightOptions.size(size);
        var shading = light.shading();
        var lighting = light.lighting().withLinearLight(linearLight.on(surface.capture()));
        Relief.Eye at = null;
        if (eye != null) {
            double[] e = LightOptions.point("--eye", eye, "0.2,0.5,1.5");
            if (!(e[2] > 0)) throw new BadInputException("--eye '" + eye + "': z must be above the canvas (> 0)");
            at = new Relief.Eye(e[0], e[1], e[2]);
            lighting = lighting.withViewer(e[0], e[1], e[2]);   // highlights follow the same eye
        }
        Relief r = relief.relief(at);
        ReliefMaps reliefMaps = surface.heights() != null && r.usesHeight() ? relief.maps(surface.heights(), surface.chainDepth()) : null;
        if (reliefMaps == null) {
            if (at != null) throw new BadInputException("--eye needs a height map: give PAINTING, or --height with --colour and --normal");
            r = Relief.NONE;
        }
        RgbaImage image;
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(surface.colour(), surface.normals(), reliefMaps,
                     notice -> spec.commandLine().getErr().println("treps: " + notice))) {
            image = renderer.render(textures, shading, lighting, r, wh[0], wh[1]);
        }
        ImageFiles.writePng(image, out, surface.inputs().toArray());
        return Main.OK;
    }
}
