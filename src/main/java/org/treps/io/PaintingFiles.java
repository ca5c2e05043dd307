package org.treps.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.Progress;

/** Opens whatever a user points TRePS at: a stroke-painting folder, its painting.xml, or a plain image. */
public final class PaintingFiles {
    private PaintingFiles() {}

    /**
     * A folder (holding painting.xml) or an .xml file is read as a stroke painting; any other file as a
     * plain image (PNG, JPEG, GIF, BMP, 16-bit gray or RGB PNG), which becomes a painting with no strokes;
     * a 16-bit image keeps its depth for the starting height ({@link Painting#deepColour()}).
     *
     * @throws BadInputException when the path is missing, unreadable or not a valid painting
     */
    public static Painting open(Path path) {
        return open(path, Progress.NONE);
    }

    /** As {@link #open(Path)}; {@code progress} hears how much of a stroke file has been checked (bytes). */
    public static Painting open(Path path, Progress progress) {
        return open(path, progress, false);
    }

    /**
     * As {@link #open(Path)}, for a painting about to be built: a stroke painting's first atlas pages
     * start decoding on a background thread while painting.xml is still being checked.
     */
    public static Painting openToBuild(Path path) {
        return openToBuild(path, Progress.NONE);
    }

    /** As {@link #openToBuild(Path)}; {@code progress} hears how much of a stroke file has been checked (bytes). */
    public static Painting openToBuild(Path path, Progress progress) {
        return open(path, progress, true);
    }

    private static Painting open(Path path, Progress progress, boolean toBuild) {
        // a capture's folder (treps capture --out-dir) is recognised by its manifest before anything else
        if (org.treps.io.capture.CaptureFolder.is(path)) return org.treps.io.capture.CaptureFolder.open(path);
        if (Files.isDirectory(path)) {
            Path xml = path.resolve(StrokeFileWriter.XML_NAME);
            if (!Files.isRegularFile(xml))
                throw new BadInputException(path, "is a folder without " + StrokeFileWriter.XML_NAME + ", so not a stroke painting");
            return toBuild ? StrokeFileReader.readToBuild(xml, progress) : StrokeFileReader.read(xml, progress);
        }
        if (!Files.exists(path)) throw new BadInputException(path, "file not found");
        if (!Files.isRegularFile(path)) throw new BadInputException(path, "is not a regular file");
        if (looksLikeXml(path)) return toBuild ? StrokeFileReader.readToBuild(path, progress) : StrokeFileReader.read(path, progress);
        // 8-bit PNGs (the common case) skip ImageIO; they have no deeper samples to keep
        org.treps.model.RgbaImage png = ImageFiles.readCommonPng(path);
        if (png != null) return Painting.ofImage(nameOf(path), path, png, null);
        // a 16-bit gray height map likewise, its 8-bit colour made only if something asks for it
        org.treps.model.DeepImage gray16 = ImageFiles.readGray16Png(path);
        if (gray16 != null) return Painting.ofDeepImage(nameOf(path), path, gray16, () -> ImageFiles.toRgba(gray16));
        java.awt.image.BufferedImage image = ImageFiles.readBuffered(path);
        return Painting.ofImage(nameOf(path), path, ImageFiles.toRgba(image), ImageFiles.deep(image));
    }

    /**
     * The name {@link #open} gives the painting at {@code path}, known without reading it: a folder's
     * own name, a stroke file's folder name, an image's file name without its extension. Batch builds
     * name their outputs by it before any painting is open.
     */
    public static String nameOf(Path path) {
        Path abs = path.toAbsolutePath().normalize();
        if (!Files.isDirectory(abs) && abs.getFileName() != null && abs.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith(".xml"))
            abs = abs.getParent();
        if (Files.isDirectory(abs)) return abs.getFileName() == null ? "painting" : abs.getFileName().toString();
        String name = abs.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }

    /** By name, or by content for a stroke file under another name. */
    private static boolean looksLikeXml(Path path) {
        String name = path.getFileName().toString().toLowerCase(java.util.Locale.ROOT);
        if (name.endsWith(".xml")) return true;
        try (InputStream in = Files.newInputStream(path)) {
            byte[] head = in.readNBytes(64);
            int i = 0;
            if (head.length >= 3 && (head[0] & 0xFF) == 0xEF && (head[1] & 0xFF) == 0xBB && (head[2] & 0xFF) == 0xBF) i = 3;
            while (i < head.length && Character.isWhitespace(head[i])) i++;
            return i < head.length && head[i] == '<';
        } catch (IOException e) {
            throw new BadInputException(path, "cannot read (" + e.getMessage() + ")", e);
        }
    }

    /**
     * Decodes every image {@code painting} is read from (the colour image and each atlas page), which
     * opening it only checks by header, and refuses the first that is truncated or corrupt.
     *
     * @return how many images were decoded
     * @throws BadInputException naming the image that does not decode
     */
    public static int decodeEveryImage(Painting painting) {
        if (painting.isPlainImage()) {
            painting.colour();   // decoded when opened; here for a painting made in memory
            return 1;
        }
        int n = 0;
        for (Path f : painting.files()) {
            if (f.equals(painting.source()) || !Files.isRegularFile(f) || looksLikeXml(f)) continue;
            ImageFiles.readBuffered(f);
            n++;
        }
        return n;
    }
}
