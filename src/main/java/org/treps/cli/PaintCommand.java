package org.treps.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.treps.io.AtomicFolders;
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
    private static final AtomicFolders.Kind PAINTING = new AtomicFolders.Kind("stroke painting", n -> PAINTING_FILE.matcher(n).matches());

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
        checkOutputFolder();
        RgbaImage image = ImageFiles.read(photo);
        if (width != null) image = PainterlyRenderer.resize(image, width);
        PainterlyRenderer.Settings settings = new PainterlyRenderer.Settings(chosen, strokes == null ? 0 : strokes, seed);
        // painted beside the folder and swapped in whole: an earlier painting stays complete until the new one is,
        // and none of its atlas pages outlives it
        PainterlyRenderer.Summary[] summary = new PainterlyRenderer.Summary[1];
        RgbaImage toPaint = image;
        AtomicFolders.write(out, PAINTING, work -> {
            try (ConsoleProgress progress = new ConsoleProgress("painting")) {
                summary[0] = PainterlyRenderer.paint(toPaint, settings, work, progress);
            }
        }, photo);
        PainterlyRenderer.Summary done = summary[0];
        spec.commandLine().getOut().printf("%s: %dx%d, %d strokes in %d layers, %d atlas page%s%n", out, done.width(), done.height(),
                done.strokes(), done.radii().size(), done.atlasPages(), done.atlasPages() == 1 ? "" : "s");
        spec.commandLine().getOut().flush();
        return Main.OK;
    }

    /** Refuses a file in place of the folder, a folder holding something other than a painting, and a photo the painting would replace. */
    private void checkOutputFolder() {
        if (Files.exists(out) && !Files.isDirectory(out)) throw new BadInputException(out, "is a file, not a folder");
        if (!Files.isDirectory(out)) return;
        Path folder = out.toAbsolutePath().normalize();
        Path source = photo.toAbsolutePath().normalize();
        if (folder.equals(source.getParent()) && PAINTING_FILE.matcher(source.getFileName().toString()).matches())
            throw new BadInputException(photo, "the photo would be overwritten by the painting in " + out + "; choose another folder");
        boolean empty;
        try (Stream<Path> entries = Files.list(out)) {
            empty = entries.findAny().isEmpty();
        } catch (IOException e) {
            throw new BadInputException(out, "cannot list the folder (" + e.getMessage() + ")", e);
        }
        // a painting goes into a new or empty folder, or replaces an earlier one (whose other files it keeps)
        if (!empty && !Files.isRegularFile(out.resolve(StrokeFileWriter.XML_NAME)))
            throw new BadInputException(out, "folder is not empty and holds no stroke painting (no "
                    + StrokeFileWriter.XML_NAME + "); choose a new or empty folder");
    }
}
