package org.treps.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.treps.model.BadInputException;

/**
 * Every input of a batch of paintings, which no output of the batch may replace: painting {@code x} writes
 * {@code x_height.png}, which may be another painting of the same batch (a batch built into its own folder twice).
 * The paths given, and for a stroke painting its folder, painting.xml and painting.png, are known without reading
 * anything; the atlas pages only by reading painting.xml, which is done only for a painting whose folder holds an
 * output, so a large batch is not read twice.
 */
public final class BatchInputs {
    /** A stroke painting as given (its folder or its stroke file), and its folder with links resolved. */
    private record StrokePainting(Path given, Path folder) {}

    private final InputFiles named;
    private final List<StrokePainting> strokeFolders;
    private final Map<StrokePainting, InputFiles> strokeFiles = new HashMap<>();

    private BatchInputs(InputFiles named, List<StrokePainting> strokeFolders) {
        this.named = named;
        this.strokeFolders = strokeFolders;
    }

    /** The inputs of {@code paintings} (as {@link PaintingFiles#open} takes them) and {@code more} (the chain file; null left out). */
    public static BatchInputs of(List<Path> paintings, Path... more) {
        InputFiles named = InputFiles.of(more);
        List<StrokePainting> folders = new ArrayList<>();
        for (Path p : paintings) {
            named = named.and(p);
            // a capture folder: every file in it is an input (its maps are what the build reads)
            if (org.treps.io.capture.CaptureFolder.is(p)) named = named.and(org.treps.io.capture.CaptureFolder.filesIn(p));
            boolean strokeFile = Files.isRegularFile(p) && p.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith(".xml");
            Path folder = strokeFile ? p.toAbsolutePath().getParent() : Files.isRegularFile(p.resolve(StrokeFileWriter.XML_NAME)) ? p : null;
            if (folder == null) continue;   // an image (named above), or not a painting at all (its build says so)
            named = named.and(folder, folder.resolve(StrokeFileWriter.XML_NAME), folder.resolve(StrokeFileWriter.IMAGE_NAME));
            folders.add(new StrokePainting(p, real(folder)));
        }
        return new BatchInputs(named, folders);
    }

    /**
     * Throws when {@code output} is an input of the batch.
     *
     * @throws BadInputException naming the output and the input it would replace
     */
    public void refuse(Path output) {
        refuse(output, named);
        Path where = real(output.toAbsolutePath().normalize());
        for (StrokePainting p : strokeFolders)
            if (where.startsWith(p.folder())) refuse(output, strokeFiles.computeIfAbsent(p, BatchInputs::filesOf));
    }

    private void refuse(Path output, InputFiles inputs) {
        Path in = indexes.computeIfAbsent(inputs, Index::new).find(output);
        if (in != null)
            throw new BadInputException(output, "is " + in + ", an input of this batch; refusing to overwrite an input file, choose another output folder");
    }

    private final Map<InputFiles, Index> indexes = new java.util.IdentityHashMap<>();

    /**
     * The inputs by path and by file identity ({@link InputFiles#same}'s two tests), so that checking the 3N outputs of
     * a batch against its N inputs costs one look-up each, not N comparisons.
     */
    private static final class Index {
        private final Map<Path, Path> byPath = new HashMap<>();
        private final Map<Object, Path> byKey = new HashMap<>();
        /** Inputs whose file system gives no identity key: compared one by one. */
        private final List<Path> unkeyed = new ArrayList<>();

        Index(InputFiles inputs) {
            for (Path in : inputs.files()) {
                byPath.putIfAbsent(in.toAbsolutePath().normalize(), in);
                Object key = key(in);
                if (key != null) byKey.putIfAbsent(key, in);
                else if (Files.exists(in)) unkeyed.add(in);
            }
        }

        Path find(Path output) {
            Path in = byPath.get(output.toAbsolutePath().normalize());
            if (in != null) return in;
            Object key = key(output);
            if (key != null && byKey.containsKey(key)) return byKey.get(key);
            for (Path u : unkeyed) if (InputFiles.same(output, u)) return u;
            return null;
        }

        /** The file's identity (device and inode on Unix), through links; null when it does not exist or has none. */
        private static Object key(Path p) {
            try {
                return Files.readAttributes(p, java.nio.file.attribute.BasicFileAttributes.class).fileKey();
            } catch (IOException missing) {
                return null;
            }
        }
    }

    /** Every file a stroke painting is read from; when it cannot be read, every file in its folder (it keeps them all safe). */
    private static InputFiles filesOf(StrokePainting p) {
        try {
            return InputFiles.of(PaintingFiles.open(p.given()));
        } catch (BadInputException unreadable) {
            try (Stream<Path> files = Files.walk(p.folder())) {
                return InputFiles.of(files.toArray(Path[]::new));
            } catch (IOException | java.io.UncheckedIOException e) {
                throw new BadInputException(p.folder(), "cannot list the painting's folder (" + e.getMessage() + ")", e);
            }
        }
    }

    /** The path with links resolved as far as it exists, so an output reached through a link is found in its real folder. */
    private static Path real(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        Path existing = abs;
        while (existing != null && !Files.exists(existing)) existing = existing.getParent();
        if (existing == null) return abs;
        try {
            return existing.toRealPath().resolve(existing.relativize(abs));
        } catch (IOException e) {
            return abs;
        }
    }
}
