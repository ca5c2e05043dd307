package org.treps.io.maps;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.treps.io.AtomicFiles;
import org.treps.io.ImageFiles;
import org.treps.io.InputFiles;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/**
 * Normal maps as RGB images: channel c = round((n + 1) / 2 * 255), so flat (0,0,1) is (128,128,255); or,
 * 16-bit PNG, c = round((n + 1) / 2 * 65535) (the numbers: {@link NormalMapPixels}).
 * The Y convention (up = OpenGL, down = DirectX, where green is flipped) goes into a PNG tEXt entry
 * {@value #Y_KEYWORD} and into the file name the CLI suggests ({@code _normal_gl}, {@code _normal_dx}).
 * Imports undo the flip when that entry says down, and refuse images whose pixels are not unit normals
 * (the checks: {@link NormalMapRows}).
 */
public final class NormalMapFiles {
    public static final String Y_KEYWORD = "NormalY";

    private NormalMapFiles() {}

    /** "painting_normal_gl.png" or "painting_normal_dx.png" next to {@code base} (its extension dropped). */
    public static Path suggestName(Path base, YAxis y) {
        String name = base.getFileName().toString();
        int dot = name.lastIndexOf('.');
        if (dot > 0) name = name.substring(0, dot);
        return base.resolveSibling(name + (y == YAxis.UP ? "_normal_gl" : "_normal_dx") + ".png");
    }

    /** Starts encoding {@code map} for {@link #write(NormalMap, Path, YAxis, int, Path...)}; see {@link PendingNormalMap}. */
    public static PendingNormalMap encodeAhead(NormalMap map, Path target, YAxis y, int bits, Path... inputs) {
        return new PendingNormalMap(map, target, y, bits, inputs);
    }

    /** Writes {@code map} (+y up) in convention {@code y} as an 8-bit image, atomically; never over one of {@code inputs}. */
    public static void write(NormalMap map, Path target, YAxis y, Path... inputs) {
        write(map, target, y, 8, inputs);
    }

    /**
     * Writes {@code map} (+y up) in convention {@code y}, atomically; never over one of {@code inputs}.
     * {@code bits} is 8 or 16 (16 only as PNG: RGB with 16 bits a channel, c = round((n + 1) / 2 * 65535)).
     */
    public static void write(NormalMap map, Path target, YAxis y, int bits, Path... inputs) {
        InputFiles.of(inputs).refuse(target);
        MapFormat format = MapFormat.of(target);
        if (bits != 8 && bits != 16) throw new BadInputException(target, "normal maps are 8 or 16 bits, not " + bits);
        if (bits == 16 && format != MapFormat.PNG)
            throw new BadInputException(target, "16-bit normal maps need PNG; " + format + " holds 8 bits");
        if (format == MapFormat.PNG) {
            ImageFiles.writePng(bits == 16 ? NormalMapPixels.pngPixels16(map, y) : NormalMapPixels.pngPixels(map, y),
                    NormalMapConvention.text(y), target, inputs);
            return;
        }
        BufferedImage img = NormalMapPixels.toImage(map, y);
        AtomicFiles.write(target, temp -> {
            if (!ImageIO.write(img, format.imageIoName, temp.toFile())) throw new IOException("no " + format + " writer for RGB");
        }, inputs);
    }

    /** {@code map} encoded in convention {@code y} with {@code bits} (8 or 16) a channel, for writers that embed it (GLB). */
    public static BufferedImage toImage(NormalMap map, YAxis y, int bits) {
        return bits == 16 ? NormalMapPixels.toImage16(map, y) : NormalMapPixels.toImage(map, y);
    }

    /** The convention recorded in a PNG's tEXt entry, or null when the file records none. */
    public static YAxis recordedConvention(Path file) {
        return NormalMapConvention.recorded(file);
    }

    /**
     * Imports a normal map for a painting of {@code width x height}. Its Y convention is the one its PNG
     * records, else {@code assumed}. Refuses a map of another size, and an image that is not a normal map:
     * more than 5% of the pixels decode to vectors whose length is off 1 by more than 15%, or point into
     * the canvas (z < 0). The message says which check failed.
     */
    public static NormalMap read(Path file, int width, int height, YAxis assumed) {
        return NormalMapRows.held(file, width, height, assumed).whole(file);
    }

    /**
     * The normal map {@link #read} would give, checked as it checks it, but held as its file's samples (3 bytes a
     * pixel at 8 bits, against 12 for the unit vectors) and decoded a band of rows at a time, for a canvas too large to
     * hold as vectors (the web page of a 16k painting: docs/performance.md).
     */
    public static NormalMapRows open(Path file, int width, int height, YAxis assumed) {
        return NormalMapRows.checked(file, width, height, assumed);
    }

    /**
     * As {@link #open}, but an 8-bit RGB PNG is not held at all: it is read from its file twice, row by row, once to
     * check it and once, top to bottom, as {@link NormalMapRows#decode} asks (io.PngRgbRows); any other file is held as open holds it.
     */
    public static NormalMapRows stream(Path file, int width, int height, YAxis assumed) {
        return NormalMapRows.streamed(file, width, height, assumed);
    }
}
