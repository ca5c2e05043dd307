package org.treps.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import org.treps.compose.BuildOptions;
import org.treps.compose.Surface;
import org.treps.compose.SurfaceBuilder;
import org.treps.filters.FilterChain;
import org.treps.compose.relief.HorizonBaker;
import org.treps.compose.relief.ReliefDepth;
import org.treps.io.BatchInputs;
import org.treps.io.InputFiles;
import org.treps.io.PaintingFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.io.chain.ChainPresets;
import org.treps.io.maps.HeightMapFiles;
import org.treps.io.maps.NormalMapFiles;
import org.treps.io.maps.SurfaceFiles;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.YAxis;

/**
 * {@code treps build P1 P2 ... --out-dir DIR}: several paintings in one JVM, a few in flight at once,
 * each written as DIR/NAME_height.png and DIR/NAME_normal_gl.png (or _dx), and DIR/NAME_ao.png with --ao. No output
 * may be an input of any painting of the batch (checked before the first write). A bad painting costs one
 * line on stderr and the others go on; the exit code says whether any failed.
 */
final class BatchBuild {
    private static final Set<String> IMAGE_EXTENSIONS = Set.of("png", "jpg", "jpeg", "gif", "bmp");

    /** One painting's outcome: a line for stdout, or for stderr with the exit code it stands for. */
    private record Outcome(String line, int code) {}

    private final String chain;
    private final FilterChain filterChain;
    private final Path outDir;
    private final int bits;
    private final YAxis y;
    private final int jobs;
    private final int threadsEach;
    private final boolean ao;

    /** @param ao also write each painting's ambient occlusion map, DIR/NAME_ao.png (as {@code build --ao}) */
    BatchBuild(String chain, Path outDir, int bits, YAxis y, int jobs, int threadsEach, boolean ao) {
        this.chain = chain;
        this.filterChain = ChainPresets.presetOrFile(chain);
        this.outDir = outDir;
        this.bits = bits;
        this.y = y;
        this.jobs = jobs;
        this.threadsEach = threadsEach;
        this.ao = ao;
    }

    /** The files painting {@code name} writes, height map first: the names before any painting is built. */
    private List<Path> outputsOf(String name) {
        List<Path> files = new ArrayList<>(List.of(outDir.resolve(name + "_height.png"),
                NormalMapFiles.suggestName(outDir.resolve(name), y != null ? y : SurfaceBuilder.yAxisOf(filterChain))));
        if (ao) files.add(aoFile(name));
        return files;
    }

    private Path aoFile(String name) { return outDir.resolve(name + "_ao.png"); }

    /**
     * The paintings the arguments name, in order: a painting as it is, and a folder that is not itself a
     * stroke painting or a capture as the paintings it holds (stroke-painting folders, captures and images, sorted by name).
     */
    static List<Path> expand(List<Path> arguments) {
        List<Path> out = new ArrayList<>();
        for (Path p : arguments) {
            if (Files.isDirectory(p) && !Files.isRegularFile(p.resolve(StrokeFileWriter.XML_NAME)) && !org.treps.io.capture.CaptureFolder.is(p)) {
                List<Path> held = heldPaintings(p);
                // an empty collection stays in the list, so that building it reports what is wrong
                if (held.isEmpty()) out.add(p);
                else out.addAll(held);
            } else {
                out.add(p);
            }
        }
        return out;
    }

    private static List<Path> heldPaintings(Path folder) {
        List<Path> held = new ArrayList<>();
        try (DirectoryStream<Path> entries = Files.newDirectoryStream(folder)) {
            for (Path e : entries) {
                String name = e.getFileName().toString();
                if (name.startsWith(".")) continue;
                int dot = name.lastIndexOf('.');
                String ext = dot < 0 ? "" : name.substring(dot + 1).toLowerCase(Locale.ROOT);
                if (Files.isRegularFile(e.resolve(StrokeFileWriter.XML_NAME)) || org.treps.io.capture.CaptureFolder.is(e)
                        || Files.isRegularFile(e) && IMAGE_EXTENSIONS.contains(ext))
                    held.add(e);
            }
        } catch (IOException e) {
            throw new BadInputException(folder, "cannot list the folder (" + e.getMessage() + ")", e);
        }
        held.sort(null);
        return held;
    }

    /**
     * Shard {@code index} (1-based) of {@code count}: every count-th painting, starting with the
     * index-th. The shards 1/N .. N/N of one list hold each of its paintings exactly once.
     */
    static <T> List<T> shard(List<T> all, int index, int count) {
        List<T> mine = new ArrayList<>();
        for (int i = index - 1; i < all.size(); i += count) mine.add(all.get(i));
        return mine;
    }

    /**
     * Builds every painting and prints one line for each, in the order given, once the progress bar is
     * gone (lines between its redraws would tear it). Returns the exit code: 3 when any painting was
     * bad (1 when the only failures were internal errors).
     *
     * @param wholeBatch every painting of the batch, the other shards' too (they are read while this shard writes)
     * @throws BadInputException when an output of {@code paintings} is an input of {@code wholeBatch}, before any write
     */
    int run(List<Path> paintings, List<Path> wholeBatch, PrintWriter out, PrintWriter err) {
        refuseOutputsOntoInputs(paintings, wholeBatch);
        Map<String, Path> claimed = new HashMap<>();
        List<Future<Outcome>> outcomes = new ArrayList<>();
        AtomicInteger done = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Math.min(jobs, paintings.size())), r -> {
            Thread t = new Thread(r, "treps-batch");
            t.setDaemon(true);
            return t;
        });
        try (ConsoleProgress progress = new ConsoleProgress("build " + paintings.size() + " paintings")) {
            progress.update(0, paintings.size());
            for (Path p : paintings) {
                // two paintings of one name would write the same two files: the first keeps them
                Path first = claimed.putIfAbsent(PaintingFiles.nameOf(p), p);
                if (first != null) {
                    done.incrementAndGet();
                    outcomes.add(java.util.concurrent.CompletableFuture.completedFuture(new Outcome("treps: " + p + ": has the same name as "
                            + first + ", so its maps would replace that one's; left out", Main.BAD_INPUT)));
                    continue;
                }
                outcomes.add(pool.submit(() -> {
                    Outcome o = buildOne(p);
                    progress.update(done.incrementAndGet(), paintings.size());
                    return o;
                }));
            }
            for (Future<Outcome> f : outcomes) {
                try {
                    f.get();
                } catch (java.util.concurrent.ExecutionException e) {
                    // buildOne catches everything it can; what is left shows up below
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return Main.INTERNAL_ERROR;
                }
            }
        } finally {
            pool.shutdownNow();
        }
        int worst = Main.OK, failed = 0;
        for (Future<Outcome> f : outcomes) {
            Outcome o;
            try {
                o = f.get();
            } catch (java.util.concurrent.ExecutionException | InterruptedException e) {
                OutOfMemoryError oom = OutOfMemory.find(e);
                o = oom != null ? new Outcome(OutOfMemory.line("build", oom), Main.OUT_OF_MEMORY)
                        : new Outcome("treps: internal error: " + e.getCause(), Main.INTERNAL_ERROR);
            }
            if (o.code() == Main.OK) {
                out.println(o.line());
            } else {
                failed++;
                err.println(o.line());
                worst = Math.max(worst, o.code());
            }
        }
        out.printf(Locale.ROOT, "built %d of %d paintings into %s%s%n", paintings.size() - failed, paintings.size(),
                outDir.toString().isEmpty() ? "." : outDir, failed == 0 ? "" : " (" + failed + " failed, see above)");
        out.flush();
        err.flush();
        return worst;
    }

    /**
     * Every output of the batch against every input of the batch, before the first write: painting x writes
     * x_height.png, which may be another painting of this batch (a folder built into itself a second time), read by
     * another job at that very moment.
     *
     * @throws BadInputException for the first output that is an input, with nothing written
     */
    private void refuseOutputsOntoInputs(List<Path> paintings, List<Path> wholeBatch) {
        BatchInputs inputs = BatchInputs.of(wholeBatch, ChainPresets.fileOf(chain));
        Set<String> names = new java.util.HashSet<>();
        for (Path p : paintings) {
            String name = PaintingFiles.nameOf(p);
            if (names.add(name)) for (Path o : outputsOf(name)) inputs.refuse(o);
        }
    }

    private Outcome buildOne(Path path) {
        try {
            Painting p = PaintingFiles.openToBuild(path);
            InputFiles inputs = InputFiles.of(p).and(ChainPresets.fileOf(chain));
            Surface surface = SurfaceBuilder.build(p, filterChain, BuildOptions.defaults().withThreads(threadsEach));
            List<Path> written = new ArrayList<>(SurfaceFiles.write(surface, outDir, p.name(), bits, y, inputs.toArray()));
            if (ao) {
                Path file = aoFile(p.name());
                HeightMapFiles.write(HorizonBaker.bake(surface.heightMap(), ReliefDepth.of(filterChain)).ambientOcclusion(), file, bits, inputs.toArray());
                written.add(file);
            }
            return new Outcome(String.format(Locale.ROOT, "%s: %dx%d, %d strokes -> %s", p.name(), p.width(), p.height(), p.strokeCount(),
                    String.join(", ", written.stream().map(Path::toString).toList())), Main.OK);
        } catch (BadInputException e) {
            return new Outcome("treps: " + e.getMessage(), Main.BAD_INPUT);
        } catch (OutOfMemoryError e) {
            // the other paintings go on: this one's heap is given back as the error unwinds
            return new Outcome(OutOfMemory.line("build " + path, e), Main.OUT_OF_MEMORY);
        } catch (RuntimeException e) {
            OutOfMemoryError oom = OutOfMemory.find(e);
            if (oom != null) return new Outcome(OutOfMemory.line("build " + path, oom), Main.OUT_OF_MEMORY);
            return new Outcome("treps: internal error building " + path + ": " + e, Main.INTERNAL_ERROR);
        }
    }
}
