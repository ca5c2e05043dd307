package org.treps.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.treps.io.ImageFiles;
import org.treps.io.StrokeFileWriter;
import org.treps.painterly.PainterlyRenderer;
import org.treps.painterly.PainterlyStyle;
import org.treps.model.BadInputException;
import org.treps.model.RgbaImage;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code treps paint PHOTO OUTDIR}: makes a stroke painting from a photo, in Hertzmann's painterly manner. */
@Command(name = "paint", mixinStandardHelpOptions = true,
        description = {"Paints a photo with curved brush strokes (Hertzmann 1998) and writes it as a stroke painting folder.",
                "The same photo, options and seed always give the same files."})
final class PaintCommand implements Callable<Integer> {
    /** Files a stroke painting folder holds; anything matching is ours to replace. */
    private static final Pattern PAINTING_FILE = Pattern.compile("painting\\.(xml|png)|strokes-\\d+\\.png");

    @Spec CommandSpec spec;

    @Parameters(index = "0", paramLabel = "PHOTO", description = "The photo to paint (PNG, JPEG, GIF, BMP).")
    Path photo;

    @Parameters(index = "1", paramLabel = "OUTDIR",
            description = "Folder for the stroke painting: new, empty, or an earlier stroke painting to replace.")
    Path out;

    @Option(names = "--strokes", paramLabel = "N",
            description = "Aim for about N strokes (never more): the detail threshold, then the brush sizes, are fitted to the count.")
    Integer strokes;

    @Option(names = "--seed", paramLabel = "S", defaultValue = "1", description = "Random seed (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--style", paramLabel = "NAME", defaultValue = "impressionist",
            description = "impressionist, expressionist, pointillist or colorist-wash (default: ${DEFAULT-VALUE}).")
    String style;

    @Option(names = "--width", paramLabel = "W", description = "Scale the photo to W pixels wide first (aspect kept).")
    Integer width;

    @Override public Integer call() {
        PainterlyStyle chosen = PainterlyStyle.byName(style);
        if (chosen == null) throw new BadInputException("--style: unknown style '" + style + "'; choose one of " + PainterlyStyle.names());
        if (strokes != null && strokes < 1) throw new BadInputException("--strokes: need at least 1, was " + strokes);
        if (width != null && (width < 8 || width > 8192)) throw new BadInputException("--width: need 8..8192 pixels, was " + width);
        boolean replacing = checkOutputFolder();
        RgbaImage image = ImageFiles.read(photo);
        if (width != null) image = PainterlyRenderer.resize(image, width);
        PainterlyRenderer.Settings settings = new PainterlyRenderer.Settings(chosen, strokes == null ? 0 : strokes, seed);
        // an earlier painting is replaced only once the new one is complete: paint next to it, then move in
        Path work = replacing ? scratchFolder() : out;
        PainterlyRenderer.Summary summary;
        try {
            try (ConsoleProgress progress = new ConsoleProgress("painting")) {
                summary = PainterlyRenderer.paint(image, settings, work, progress);
            }
            if (replacing) moveInto(work, summary.atlasPages());
        } finally {
            if (replacing) deleteFolder(work);
        }
        removeStalePages(summary.atlasPages());
        spec.commandLine().getOut().printf("%s: %dx%d, %d strokes in %d layers, %d atlas page%s%n", out, summary.width(), summary.height(),
                summary.strokes(), summary.radii().size(), summary.atlasPages(), summary.atlasPages() == 1 ? "" : "s");
        spec.commandLine().getOut().flush();
        return Main.OK;
    }

    private Path scratchFolder() {
        Path parent = out.toAbsolutePath().normalize().getParent();
        try {
            return Files.createTempDirectory(parent, "." + out.getFileName() + ".painting-");
        } catch (IOException e) {
            throw new BadInputException(parent, "cannot make a scratch folder to paint in (" + e.getMessage() + ")", e);
        }
    }

    /** Moves the new painting's files over the old ones; painting.xml last, so it never names a page not yet there. */
    private void moveInto(Path work, int pages) {
        List<String> names = new ArrayList<>();
        for (int p = 0; p < pages; p++) names.add("strokes-" + p + ".png");
        names.add(StrokeFileWriter.IMAGE_NAME);
        names.add(StrokeFileWriter.XML_NAME);
        for (String name : names) {
            try {
                Files.move(work.resolve(name), out.resolve(name), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (IOException e) {
                throw new BadInputException(out.resolve(name), "cannot move the new painting into place (" + e.getMessage() + ")", e);
            }
        }
    }

    private static void deleteFolder(Path folder) {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(f);
        } catch (IOException | UncheckedIOException e) {
            // a leftover dot-folder of scratch files is harmless; the painting itself is complete
        }
    }

    /**
     * Refuses a folder that holds anything but an earlier stroke painting, and never writes over the photo.
     * @return whether the folder holds an earlier painting, which the new one replaces
     */
    private boolean checkOutputFolder() {
        if (Files.exists(out) && !Files.isDirectory(out)) throw new BadInputException(out, "is a file, not a folder");
        if (!Files.isDirectory(out)) return false;
        Path folder = out.toAbsolutePath().normalize();
        Path source = photo.toAbsolutePath().normalize();
        if (folder.equals(source.getParent()) && PAINTING_FILE.matcher(source.getFileName().toString()).matches())
            throw new BadInputException(photo, "the photo would be overwritten by the painting in " + out + "; choose another folder");
        boolean empty;
        try (DirectoryStream<Path> entries = Files.newDirectoryStream(out)) {
            empty = !entries.iterator().hasNext();
        } catch (IOException e) {
            throw new BadInputException(out, "cannot list the folder (" + e.getMessage() + ")", e);
        }
        if (empty) return false;
        if (!Files.isRegularFile(out.resolve(StrokeFileWriter.XML_NAME)))
            throw new BadInputException(out, "folder is not empty and holds no stroke painting (no "
                    + StrokeFileWriter.XML_NAME + "); choose a new or empty folder");
        return true;
    }

    /** An earlier, larger painting left atlas pages the new painting.xml no longer names. */
    private void removeStalePages(int pages) {
        for (int p = pages; ; p++) {
            Path stale = out.resolve("strokes-" + p + ".png");
            try {
                if (!Files.deleteIfExists(stale)) return;
            } catch (IOException e) {
                throw new BadInputException(stale, "cannot remove this atlas page of the earlier painting (" + e.getMessage() + ")", e);
            }
        }
    }
}
