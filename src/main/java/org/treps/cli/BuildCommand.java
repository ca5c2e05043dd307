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
import org.treps.compose.relief.ReliefDepth;
import org.treps.model.HeightMap;
import org.treps.filters.FilterChain;
import org.treps.compose.colour.ColourMix;
import org.treps.io.ImageFiles;
import org.treps.model.YAxis;
import org.treps.io.InputFiles;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.io.maps.PendingNormalMap;
import org.treps.io.maps.SurfaceFiles;
import org.treps.model.Painting;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code treps build PAINTING}: runs a filter chain and writes the height and normal maps, printing
 * the time of every filter and the total (the seed showed them in its status bar).
 */
@Command(name = "build", mixinStandardHelpOptions = true,
        description = "Build the height map and normal map of a painting (stroke folder, painting.xml or image) through a filter chain.")
public final class BuildCommand implements Callable<Integer> {
    @Parameters(paramLabel = "PAINTING", arity = "1..*",
            description = {"A stroke-painting folder, its painting.xml, or a PNG/JPEG/GIF/BMP image.",
                    "Several, or a folder holding several, build one after another into --out-dir (default: here)."})
    List<Path> paintings;

    @Option(names = "--out-dir", paramLabel = "DIR",
            description = "Write each painting's maps as DIR/NAME_height.png and DIR/NAME_normal_gl.png (_normal_dx.png with --normal-y down).")
    Path outDir;

    @Option(names = "--shard", paramLabel = "I/N",
            description = "Build only the I-th of N shares of the paintings (I from 1 to N; every N-th painting from the I-th), for a scheduler that splits a collection.")
    String shard;

    @Option(names = "--jobs", paramLabel = "K", description = "Paintings in flight at once in a batch (default: one per core).")
    Integer jobs;

    @Option(names = "--chain", paramLabel = "standard|simple|fast|complex|FILE.xml", completionCandidates = PresetNames.class, defaultValue = "standard",
            description = "A preset or a chain file (default: ${DEFAULT-VALUE}).")
    String chain;

    @Option(names = "--height", paramLabel = "OUT.png", description = "Height map to write (.png, .jpg, .gif).")
    Path heightOut;

    @Option(names = "--normal", paramLabel = "OUT.png", description = "Normal map to write (.png, .jpg, .gif).")
    Path normalOut;

    @Option(names = "--colour", paramLabel = "OUT.png",
            description = "Colour image composited from the strokes in paint order, over a white canvas (PNG).")
    Path colourOut;

    @Option(names = "--colour-mix", paramLabel = "alpha|km",
            description = "How --colour mixes a stroke with the paint beneath: alpha (sRGB over, like painting.png) or km (Kubelka-Munk pigment mixing; the default).")
    String colourMix;

    @Option(names = "--ground", paramLabel = "#RRGGBB", description = "The canvas colour under the strokes for --colour (default: #FFFFFF, white gesso).")
    String ground;

    /** What --ao alone stands for: NAME is the painting's name, as in the batch's other outputs. */
    static final String AO_BY_NAME = "NAME_ao.png";

    @Option(names = "--ao", paramLabel = "OUT.png", arity = "0..1", fallbackValue = AO_BY_NAME,
            description = {"Ambient occlusion map to write: gray, white = open, black = walled in; as deep as --bits, at the chain's NormalMap depth.",
                    "Alone (or as " + AO_BY_NAME + "): NAME_ao.png, in --out-dir for a batch."})
    Path aoOut;

    @Option(names = "--bits", paramLabel = "8|16", defaultValue = "8", description = "Bits a channel of both maps; 16 needs PNG (default: ${DEFAULT-VALUE}).")
    int bits;

    @Option(names = "--normal-y", paramLabel = "up|down",
            description = "Green points up (OpenGL) or down (DirectX); default: the chain's NormalMap setting, else up.")
    String normalY;

    @Option(names = "--threads", paramLabel = "N", description = "Worker threads for the stroke filters (default: one per core). Any N gives the same result.")
    Integer threads;

    @Spec CommandSpec spec;

    @Override public Integer call() {
        if (bits != 8 && bits != 16) throw new CommandLine.ParameterException(spec.commandLine(), "--bits must be 8 or 16, was " + bits);
        int n = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (n < 1 || n > BuildOptions.MAX_THREADS)
            throw new CommandLine.ParameterException(spec.commandLine(), "--threads must lie in 1.." + BuildOptions.MAX_THREADS + ", was " + n);
        YAxis y = parseY(normalY, spec.commandLine());
        BuildOptions.Colour colour = null;
        if (colourOut != null) {
            if (!colourOut.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png"))
                throw new CommandLine.ParameterException(spec.commandLine(), "--colour writes a PNG; name it .png, was " + colourOut);
            colour = ColourChoice.parse(spec.commandLine(), colourMix, ground, ColourMix.KM);
        } else if (colourMix != null || ground != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--colour-mix and --ground need --colour OUT.png");
        }
        List<Path> all = BatchBuild.expand(paintings);
        boolean batch = all.size() > 1 || outDir != null || shard != null || !all.equals(paintings);
        if (batch && colourOut != null)
            throw new CommandLine.ParameterException(spec.commandLine(), "--colour writes one painting's colour image; a batch build does not take it");
        boolean aoByName = aoOut != null && aoOut.equals(Path.of(AO_BY_NAME));
        if (batch && aoOut != null && !aoByName)
            throw new CommandLine.ParameterException(spec.commandLine(), "--ao " + aoOut + " names one painting's map; in a batch give --ao alone, "
                    + "which writes each painting's DIR/NAME_ao.png");
        if (batch) return batch(all, y);
        Path painting = paintings.get(0);

        // the chain file is read (Simple XML: ~0.1 s of class loading at start) while the painting is checked;
        // a bad chain is still the error reported first
        java.util.concurrent.FutureTask<FilterChain> chainLoad = new java.util.concurrent.FutureTask<>(() -> ChainPresets.presetOrFile(chain));
        Thread loader = new Thread(chainLoad, "treps-chain-reader");
        loader.setDaemon(true);
        loader.start();
        Painting p;
        try {
            p = PaintingSurfaces.openToBuild(painting);
        } catch (RuntimeException e) {
            awaitChain(chainLoad);
            throw e;
        }
        FilterChain filterChain = awaitChain(chainLoad);
        if (aoByName) aoOut = Path.of(p.name() + "_ao.png");
        InputFiles inputFiles = InputFiles.of(p).and(ChainPresets.fileOf(chain));
        // refused before the build, so a mistyped output costs no time
        if (heightOut != null) inputFiles.refuse(heightOut);
        if (normalOut != null) inputFiles.refuse(normalOut);
        if (aoOut != null) inputFiles.refuse(aoOut);
        if (colourOut != null) inputFiles.refuse(colourOut);
        Surface surface;
        try (ConsoleProgress progress = new ConsoleProgress("build " + p.name())) {
            surface = SurfaceBuilder.build(p, filterChain, BuildOptions.defaults().withThreads(n).withProgress(progress).withColour(colour));
        }
        YAxis convention = y != null ? y : surface.yAxis();

        Path height = heightOut, normal = normalOut;
        Path[] inputs = inputFiles.toArray();
        if (height == null && normal == null && colourOut == null && aoOut == null) {
            List<Path> written = SurfaceFiles.write(surface, Path.of(""), p.name(), bits, convention, inputs);
            height = written.get(0);
            normal = written.get(1);
        } else {
            // as SurfaceFiles.write: the normal map encoded beside the height map, written after it
            PendingNormalMap normalMap = normal == null ? null : NormalMapFiles.encodeAhead(surface.normalMap(), normal, convention, bits, inputs);
            try {
                if (height != null) HeightMapFiles.write(surface.heightMap(), height, bits, inputs);
            } catch (RuntimeException | Error e) {
                if (normalMap != null) normalMap.discard();
                throw e;
            }
            if (normalMap != null) normalMap.write();
        }

        if (colourOut != null) ImageFiles.writePng(surface.colour(), colourOut, inputs);
        if (aoOut != null) {
            HeightMap ao = HorizonBaker.bake(surface.heightMap(), ReliefDepth.of(filterChain)).ambientOcclusion();
            HeightMapFiles.write(ao, aoOut, bits, inputs);
        }

        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s: %dx%d, %d strokes, chain %s, %d thread%s%n", p.name(), p.width(), p.height(), p.strokeCount(),
                chain, n, n == 1 ? "" : "s");
        out.print(surface.timings().format());
        if (height != null) out.println("height map: " + height + " (" + bits + "-bit)");
        if (aoOut != null) out.println("occlusion map: " + aoOut + " (" + bits + "-bit, depth " + ReliefDepth.of(filterChain) + " px)");
        if (normal != null) out.println("normal map: " + normal + " (" + bits + "-bit, +Y " + (convention == YAxis.UP ? "up, OpenGL" : "down, DirectX") + ")");
        if (colourOut != null) out.printf(Locale.ROOT, "colour image: %s (%s over #%06X)%n", colourOut, colour.mix().label, colour.groundRgb());
        out.flush();
        return Main.OK;
    }

    private int batch(List<Path> all, YAxis y) {
        if (heightOut != null || normalOut != null)
            throw new CommandLine.ParameterException(spec.commandLine(), "--height and --normal name one painting's maps; for several use --out-dir");
        List<Path> mine = all;
        if (shard != null) {
            java.util.regex.Matcher m = java.util.regex.Pattern.compile("(\\d{1,9})/(\\d{1,9})").matcher(shard.trim());
            int i = m.matches() ? Integer.parseInt(m.group(1)) : 0, n = m.matches() ? Integer.parseInt(m.group(2)) : 0;
            if (n < 1 || i < 1 || i > n)
                throw new CommandLine.ParameterException(spec.commandLine(), "--shard must be I/N with 1 <= I <= N, was " + shard);
            mine = BatchBuild.shard(all, i, n);
        }
        int cores = Runtime.getRuntime().availableProcessors();
        int k = jobs == null ? cores : jobs;
        if (k < 1 || k > BuildOptions.MAX_THREADS)
            throw new CommandLine.ParameterException(spec.commandLine(), "--jobs must lie in 1.." + BuildOptions.MAX_THREADS + ", was " + k);
        // the cores are shared between the paintings in flight; any split gives the same maps
        int each = threads != null ? threads : Math.max(1, cores / Math.min(k, Math.max(1, mine.size())));
        PrintWriter out = spec.commandLine().getOut(), err = spec.commandLine().getErr();
        if (mine.isEmpty()) {
            out.println("shard " + shard + " of " + all.size() + " paintings is empty; nothing to build");
            out.flush();
            return Main.OK;
        }
        return new BatchBuild(chain, outDir == null ? Path.of("") : outDir, bits, y, k, each, aoOut != null).run(mine, all, out, err);
    }

    private static FilterChain awaitChain(java.util.concurrent.FutureTask<FilterChain> load) {
        try {
            return load.get();
        } catch (java.util.concurrent.ExecutionException e) {
            if (e.getCause() instanceof RuntimeException r) throw r;
            throw new IllegalStateException(e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while reading the chain", e);
        }
    }

    /** --normal-y's value (also for {@code mesh}); null when not given. */
    static YAxis parseY(String normalY, CommandLine cl) {
        if (normalY == null) return null;
        return switch (normalY.toLowerCase(Locale.ROOT)) {
            case "up", "gl", "opengl" -> YAxis.UP;
            case "down", "dx", "directx" -> YAxis.DOWN;
            default -> throw new CommandLine.ParameterException(cl, "--normal-y must be up or down, was " + normalY);
        };
    }
}
