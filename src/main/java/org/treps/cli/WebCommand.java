package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.model.BadInputException;
import org.treps.render.Lighting;
import org.treps.render.Relief;
import org.treps.render.ReliefMaps;
import org.treps.render.Shading;
import org.treps.web.WebExport;
import org.treps.web.WebFileScene;
import org.treps.web.WebMapFiles;
import org.treps.web.WebScene;
import org.treps.web.WebShaders;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code treps web}: a static folder that shows the lit relief in a browser (org.treps.web does the work). */
@Command(name = "web", mixinStandardHelpOptions = true,
        description = "Write a self-contained web page (WebGL 2) that shows the lit relief with the desktop's shaders: "
                + "open DIR/index.html from disk or put DIR on any static web server.")
final class WebCommand implements Callable<Integer> {
    @Mixin SurfaceOptions maps;

    @Option(names = "--out", required = true, paramLabel = "DIR",
            description = "The folder to write: new, empty, or an earlier treps web export (replaced whole).")
    Path out;

    @Mixin LightingMixin light;

    @Mixin ReliefOptions relief;

    @Mixin LinearLightOption linearLight;

    @Option(names = "--eye", paramLabel = "X,Y,Z",
            description = "Open the page seen from an eye at X,Y,Z through the frame as a window (parallax), as render --eye. Default: head-on.")
    String eye;

    @Option(names = "--title", paramLabel = "TEXT", description = "The page's title (default: the painting's name).")
    String title;

    @Option(names = "--full-horizons",
            description = "Ship the shadow and occlusion maps as the desktop uploads them: 8 bits and full size whatever their weight "
                    + "(a heavier page; by default each horizon is rounded to 16 levels, which keeps the sample within 8 MB, and "
                    + "maps above 2^20 texels are shrunk by a whole factor).")
    boolean fullHorizons;

    @CommandLine.Spec CommandLine.Model.CommandSpec spec;

    @Override public Integer call() {
        Shading shading = light.shading();
        if (!WebShaders.MODELS.contains(shading))
            throw new CommandLine.ParameterException(spec.commandLine(), "--shader " + light.shader + ": the web page draws phong, blinn-phong or cook-torrance");
        Path[] files = maps.mapFiles();
        if (files != null) {
            int[] size = ImageFiles.size(files[0]);
            if (WebExport.tiled(size[0], size[1])) return large(shading, files);
        }
        PaintingSurfaces.Surface surface = maps.surface();
        surface.inputs().refuse(out);
        Lighting lighting = light.lighting().withLinearLight(linearLight.on(surface.capture()));
        Relief.Eye at = eye();
        ReliefMaps reliefMaps = relief.maps(surface.heights(), surface.chainDepth());
        if (reliefMaps == null && at != null) throw new BadInputException("--eye needs a height map: give PAINTING, or --height with --colour and --normal");
        WebScene scene = new WebScene(title != null ? title : maps.title(), surface.colour(), surface.normals(), reliefMaps, shading, lighting, relief.relief(at), fullHorizons);
        return reported(WebExport.write(out, scene, surface.inputs().toArray()));
    }

    /**
     * A canvas cut into tiles, from ready maps: read as their files' samples and exported a band of rows at a time
     * (web.WebMapFiles), the same page as from the maps held whole in a fraction of the memory (docs/performance.md).
     */
    private Integer large(Shading shading, Path[] files) {
        InputFiles inputs = files[2] == null ? InputFiles.of(files[0], files[1]) : InputFiles.of(files);
        inputs.refuse(out);
        Lighting lighting = light.lighting().withLinearLight(linearLight.on(false));
        Relief.Eye at = eye();
        double depth = relief.depth(null);
        if (files[2] == null && at != null) throw new BadInputException("--eye needs a height map: give PAINTING, or --height with --colour and --normal");
        WebMapFiles m = WebMapFiles.open(files[0], files[1], files[2], depth);
        WebFileScene scene = new WebFileScene(title != null ? title : maps.title(), m, shading, lighting, relief.relief(at), fullHorizons);
        return reported(WebExport.write(out, scene, inputs.toArray()));
    }

    private Relief.Eye eye() {
        if (eye == null) return null;
        double[] e = LightOptions.point("--eye", eye, "0.2,0.5,1.5");
        if (!(e[2] > 0)) throw new BadInputException("--eye '" + eye + "': z must be above the canvas (> 0)");
        return new Relief.Eye(e[0], e[1], e[2]);
    }

    private Integer reported(WebExport.Report report) {
        PrintWriter o = spec.commandLine().getOut();
        if (report.tiles() > 1)
            spec.commandLine().getErr().println("treps: the maps were cut into " + report.tiles()
                    + " full-resolution tiles and coarser levels, which the page loads as its view needs them (docs/web.md)");
        o.println(String.format(Locale.ROOT, "wrote %s (%d files, %.1f MB): open %s", report.folder(), report.files().size(),
                report.bytes() / 1e6, report.folder().resolve("index.html")));
        o.flush();
        return Main.OK;
    }
}
