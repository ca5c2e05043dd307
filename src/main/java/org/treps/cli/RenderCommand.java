package org.treps.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.io.ImageFiles;
import org.treps.model.RgbaImage;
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

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() {
        PaintingSurfaces.Surface surface = maps.surface();
        surface.inputs().refuse(out);   // before the render, not after
        int[] wh = size == null ? new int[] {surface.colour().width(), surface.colour().height()} : LightOptions.size(size);
        var shading = light.shading();
        var lighting = light.lighting();
        RgbaImage image;
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(surface.colour(), surface.normals(),
                     notice -> spec.commandLine().getErr().println("treps: " + notice))) {
            image = renderer.render(textures, shading, lighting, wh[0], wh[1]);
        }
        ImageFiles.writePng(image, out, surface.inputs().toArray());
        return Main.OK;
    }
}
