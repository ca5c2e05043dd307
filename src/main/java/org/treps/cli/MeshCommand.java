package org.treps.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.compose.relief.HorizonBaker;
import org.treps.compose.relief.PaintRoughness;
import org.treps.compose.relief.ReliefDepth;
import org.treps.filters.FilterChain;
import org.treps.io.InputFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.mesh.MeshFiles;
import org.treps.io.mesh.MeshMaterial;
import org.treps.mesh.CanvasMesh;
import org.treps.mesh.GreedyTriangulator;
import org.treps.mesh.MeshSize;
import org.treps.mesh.TopSurface;
import org.treps.model.HeightMap;
import org.treps.model.Painting;
import org.treps.model.YAxis;
import org.treps.render.Varnish;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code treps mesh PAINTING --out OUT.stl|.obj|.glb}: builds the surface as {@code build} does and writes its
 * height field as an adaptive triangle mesh in millimetres (docs/exports.md).
 */
@Command(name = "mesh", mixinStandardHelpOptions = true,
        description = "Build a painting's surface and export it as a mesh: STL (a closed solid to print), OBJ (with material, colour and normal map) or GLB (binary glTF).")
public final class MeshCommand implements Callable<Integer> {
    @Parameters(paramLabel = "PAINTING", description = "A stroke-painting folder, its painting.xml, or an image.")
    Path painting;

    @Option(names = "--out", required = true, paramLabel = "OUT.stl|OUT.obj|OUT.glb", description = "The mesh to write; OBJ also writes OUT.mtl, OUT_colour.png and OUT_normal.png beside it.")
    Path out;

    @Option(names = "--chain", paramLabel = "standard|simple|fast|complex|FILE.xml", completionCandidates = PresetNames.class, defaultValue = "standard",
            description = "A preset or a chain file (default: ${DEFAULT-VALUE}).")
    String chain;

    @Option(names = "--error", paramLabel = "E", defaultValue = "0.005",
            description = "Largest distance from the surface to any pixel centre, as a fraction of the relief depth (default: ${DEFAULT-VALUE}).")
    double error;

    @Option(names = "--max-triangles", paramLabel = "N", description = "At most N triangles on the top surface; insertion stops at whichever of --error or N comes first.")
    Integer maxTriangles;

    @Option(names = "--width-mm", paramLabel = "W",
            description = "Canvas width in mm; the height follows the image (default: a capture's measured width, else " + DEFAULT_WIDTH_MM + ").")
    Double widthGiven;

    static final double DEFAULT_WIDTH_MM = 200;

    @Option(names = "--depth-mm", paramLabel = "D",
            description = "Relief depth in mm: a height of 1 stands D above the base (default: a capture's measured depth, else " + DEFAULT_DEPTH_MM + ").")
    Double depthGiven;

    static final double DEFAULT_DEPTH_MM = 2;

    @Option(names = "--base-mm", paramLabel = "B", defaultValue = "2", description = "Solid base under the relief in mm; 0 writes the top surface alone (OBJ, GLB) (default: ${DEFAULT-VALUE}).")
    double baseMm;

    @Option(names = "--normal-y", paramLabel = "up|down",
            description = "The OBJ's normal map: green up (OpenGL) or down (DirectX); default: the chain's NormalMap setting, else up. GLB is always up.")
    String normalY;

    @Option(names = "--varnish", paramLabel = "GLOSS", defaultValue = "0",
            description = "GLB: a clear coat over the paint (KHR_materials_clearcoat), 0 none to 1 freshly varnished (default: ${DEFAULT-VALUE}).")
    double varnish;

    @Option(names = "--varnish-roughness", paramLabel = "R", defaultValue = "" + Varnish.DEFAULT_ROUGHNESS,
            description = "GLB: the coat's microfacet slope, as render's option; smaller is sharper (default: ${DEFAULT-VALUE}).")
    double varnishRoughness;

    @Spec CommandSpec spec;

    @Override public Integer call() {
        CommandLine cl = spec.commandLine();
        MeshFiles.Format format = MeshFiles.Format.of(out);
        if (!(error >= 0 && error <= 1)) throw new CommandLine.ParameterException(cl, "--error must lie in 0..1 (a fraction of the depth), was " + error);
        if (maxTriangles != null && maxTriangles < 2) throw new CommandLine.ParameterException(cl, "--max-triangles must be at least 2, was " + maxTriangles);
        if (format == MeshFiles.Format.STL && baseMm == 0)
            throw new CommandLine.ParameterException(cl, "--base-mm 0 leaves an open surface, which an STL for printing cannot be; give --base-mm above 0 or write .obj/.glb");
        Painting p = PaintingSurfaces.openToBuild(painting);
        // a capture knows its relief's real depth (treps capture --pixel-mm); a depth given on the line wins
        double depthMm = depthGiven != null ? depthGiven
                : p.measured() != null && p.measured().depthMm() != null && p.measured().depthMm() > 0 ? p.measured().depthMm() : DEFAULT_DEPTH_MM;
        double widthMm = widthGiven != null ? widthGiven
                : p.measured() != null && p.measured().pixelMm() != null ? p.measured().pixelMm() * p.width() : DEFAULT_WIDTH_MM;
        MeshSize size;
        try {
            size = new MeshSize(widthMm, depthMm, baseMm);
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(cl, "--width-mm, --depth-mm, --base-mm: " + e.getMessage());
        }
        YAxis y = BuildCommand.parseY(normalY, cl);
        if (!(varnish >= 0 && varnish <= 1)) throw new CommandLine.ParameterException(cl, "--varnish must lie in 0..1, was " + varnish);
        if (!(varnishRoughness > 0 && varnishRoughness <= 1))
            throw new CommandLine.ParameterException(cl, "--varnish-roughness must lie in (0, 1], was " + varnishRoughness);

        FilterChain filterChain = ChainPresets.presetOrFile(chain);
        InputFiles inputs = InputFiles.of(p).and(ChainPresets.fileOf(chain));
        for (Path o : MeshFiles.outputs(out)) inputs.refuse(o);   // before the build, not after it
        // an STL holds the geometry alone: no normal map to compute, no colour image to decode
        boolean texturesWanted = format != MeshFiles.Format.STL;
        Surface surface = null;
        HeightMap heights;
        try (ConsoleProgress progress = new ConsoleProgress("build " + p.name())) {
            BuildOptions options = BuildOptions.defaults().withProgress(progress);
            if (texturesWanted) {
                surface = SurfaceBuilder.build(p, filterChain, options);
                heights = surface.heightMap();
            } else {
                heights = SurfaceBuilder.heightMap(p, filterChain, options);
            }
        }
        long t0 = System.nanoTime();
        TopSurface top;
        try (ConsoleProgress progress = new ConsoleProgress("mesh " + p.name() + " (cells)")) {
            top = GreedyTriangulator.triangulate(heights, error, maxTriangles == null ? Integer.MAX_VALUE : maxTriangles, progress);
        }
        CanvasMesh mesh = CanvasMesh.of(top, size);
        double meshSeconds = (System.nanoTime() - t0) / 1e9;
        MeshMaterial material = format != MeshFiles.Format.GLB ? null : new MeshMaterial(
                HorizonBaker.bake(heights, ReliefDepth.of(filterChain)).ambientOcclusion(),
                PaintRoughness.of(surface.normalMap(), PaintRoughness.DEFAULT_BASE),
                varnish, varnishRoughness);
        List<Path> written = texturesWanted
                ? MeshFiles.write(mesh, p.colour(), surface.normalMap(), material, y != null ? y : surface.yAxis(), out, inputs.toArray())
                : MeshFiles.writeGeometry(mesh, out, inputs.toArray());

        PrintWriter o = cl.getOut();
        o.printf(Locale.ROOT, "%s: %dx%d, chain %s%n", p.name(), p.width(), p.height(), chain);
        o.printf(Locale.ROOT, "mesh: %,d top triangles (a full grid has %,d), %,d in all, in %.2f s; largest error %.4f mm (%.4f of the depth)%n",
                top.triangleCount(), 2L * p.width() * p.height(), mesh.triangleCount(), meshSeconds, mesh.maxErrorMm(), top.maxError());
        o.printf(Locale.ROOT, "size: %.1f x %.1f x %.2f mm%s%n", mesh.widthMm(), mesh.heightMm(), baseMm + depthMm,
                size.closed() ? ", closed solid" : ", top surface only");
        for (Path f : written) o.println("wrote " + f);
        o.flush();
        return Main.OK;
    }

}
