package org.treps.cli;

import java.awt.GraphicsEnvironment;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.model.YAxis;
import org.treps.io.AppFolder;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;
import org.treps.render.Lighting;
import org.treps.render.Shading;
import org.treps.render.offscreen.CanvasTextures;
import org.treps.render.offscreen.OffscreenRenderer;
import org.treps.render.viewer.CanvasViewer;
import org.treps.render.viewer.Canvases;
import org.treps.render.viewer.ViewerWindow;
import org.treps.render.viewer.Viewers;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code treps demo}: the main job end to end on the bundled sample — read the stroke painting, build
 * its surface with the Standard chain, export the maps, render it lit, and open the viewer when there
 * is a display to show it on.
 */
@Command(name = "demo", description = "Build, export and render the bundled sample stroke painting (samples/astronaut-strokes).")
final class DemoCommand implements Callable<Integer> {
    static final String SAMPLE = "samples/astronaut-strokes";

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "out", description = "Where the maps and the render go (default: ${DEFAULT-VALUE}).")
    Path outDir;

    @Option(names = "--painting", paramLabel = "PAINTING", description = "Another painting to run the demo on.")
    Path painting;

    @Option(names = "--no-view", description = "Do not open the 3D viewer, even when a display is present.")
    boolean noView;

    @Option(names = "--exit-after", hidden = true, paramLabel = "SECONDS", description = "Close the viewer by itself after this long (tests).")
    Double exitAfter;

    @Spec CommandSpec spec;

    @Override public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        DemoSteps steps = DemoSteps.start(System.getenv(DemoSteps.LAUNCHER_VARIABLE));
        Path source = painting != null ? painting : findSample();
        Painting p = PaintingFiles.open(source);
        PaintingSummary.lines(p).forEach(out::println);
        out.flush();
        steps.done("read painting");

        Surface surface;
        try (ConsoleProgress progress = new ConsoleProgress("build " + p.name())) {
            surface = SurfaceBuilder.build(p, ChainPresets.load("standard"), BuildOptions.defaults().withProgress(progress));
        }
        steps.done("build");
        out.println("chain standard:");
        out.print(surface.timings().format());

        Path height = outDir.resolve(p.name() + "_height.png");
        Path normal = NormalMapFiles.suggestName(outDir.resolve(p.name()), YAxis.UP);
        Path render = outDir.resolve(p.name() + "_phong.png");
        Path[] inputs = InputFiles.of(p).toArray();
        HeightMapFiles.write(surface.heightMap(), height, 16, inputs);
        NormalMapFiles.write(surface.normalMap(), normal, YAxis.UP, inputs);
        out.println("height map:  " + height + " (16-bit)");
        out.println("normal map:  " + normal + " (+Y up, OpenGL)");
        out.flush();
        steps.done("write maps");

        RgbaImage colour = p.colour();
        try (OffscreenRenderer renderer = OffscreenRenderer.open();
             CanvasTextures textures = renderer.upload(colour, surface.normalMap(), notice -> out.println("notice: " + notice))) {
            RgbaImage lit = renderer.render(textures, Shading.PHONG, Lighting.defaults(), colour.width(), colour.height());
            ImageFiles.writePng(lit, render, inputs);
            out.println("phong render: " + render + " (" + renderer.describe() + ")");
        }
        steps.done("render (OSMesa)");
        steps.print(out);

        if (!noView && displayPresent()) {
            out.println("opening the Phong viewer; close its window to finish");
            out.flush();
            CanvasViewer viewer = Viewers.create(Shading.PHONG, Canvases.onScreen(), colour, surface.normalMap(), Lighting.defaults());
            double scale = Math.min(1.0, Math.min(1280.0 / colour.width(), 800.0 / colour.height()));
            InputFiles shown = InputFiles.of(p).and(height, normal, render);   // F5 must not replace the painting or the files just written
            ViewerWindow window = ViewerWindow.open(viewer, "TRePS demo - " + p.name(),
                    (int) (colour.width() * scale), (int) (colour.height() * scale), controls -> controls.setInputs(shown));
            ViewCommand.closeAfter(window, exitAfter);
            window.awaitClose();
        }
        return Main.OK;
    }

    private static boolean displayPresent() {
        String display = System.getenv("DISPLAY");
        return display != null && !display.isBlank() && !GraphicsEnvironment.isHeadless();
    }

    /** The bundled sample: beside the installed jar, else beside the launcher (treps.home), else under the working folder. */
    static Path findSample() {
        Path found = AppFolder.find(SAMPLE);
        if (found == null || !Files.isDirectory(found))
            throw new BadInputException(AppFolder.candidates(SAMPLE).get(0).toAbsolutePath(),
                    "the bundled sample painting is missing; reinstall TRePS, run from the TRePS folder or pass --painting");
        return found;
    }

}
