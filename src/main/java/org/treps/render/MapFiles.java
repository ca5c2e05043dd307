package org.treps.render;

import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import javax.imageio.ImageIO;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.treps.model.RgbaImage;
import org.treps.model.Sizes;

/**
 * Reads the colour and normal-map images the renderers take and writes their PNG output. A stopgap until
 * the io layer's map import/export covers it (the lead will unify); normal maps are the usual RGB
 * encoding, component = 2c/max - 1, green up, 8 or 16 bits a channel.
 */
public final class MapFiles {
    /** A decoded normal is "far from unit length" past this, and a map with more than MAX_BAD_SHARE such (or inward) pixels is refused. */
    private static final double NOT_UNIT = 0.15, MAX_BAD_SHARE = 0.05;

    private MapFiles() {}

    public static RgbaImage readColour(Path file) {
        BufferedImage image = read(file);
        int w = image.getWidth(), h = image.getHeight();
        return new RgbaImage(w, h, image.getRGB(0, 0, w, h, null, 0, w));
    }

    public static NormalMap readNormals(Path file) {
        BufferedImage image = read(file);
        Raster raster = image.getRaster();
        if (raster.getNumBands() < 3)
            throw new BadInputException(file, "a normal map needs red, green and blue channels; this image has " + raster.getNumBands());
        int w = image.getWidth(), h = image.getHeight();
        double max = (1 << image.getColorModel().getComponentSize(0)) - 1;
        float[] xyz = new float[3 * w * h];
        int[] px = new int[raster.getNumBands()];
        long farOff = 0, inward = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                raster.getPixel(x, y, px);
                double nx = 2 * px[0] / max - 1, ny = 2 * px[1] / max - 1, nz = 2 * px[2] / max - 1;
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (Math.abs(len - 1) > NOT_UNIT) farOff++;
                if (nz < 0) inward++;
                int i = 3 * (y * w + x);
                if (len == 0) { xyz[i + 2] = 1; continue; }
                xyz[i] = (float) (nx / len); xyz[i + 1] = (float) (ny / len); xyz[i + 2] = (float) (nz / len);
            }
        // the seed lit random RGB as if it were a surface; the same two checks as the io layer's import refuse it
        double n = (double) w * h;
        if (farOff > MAX_BAD_SHARE * n)
            throw new BadInputException(file, String.format(java.util.Locale.ROOT,
                    "not a normal map: %.0f%% of the pixels decode to vectors whose length is far from 1", 100 * farOff / n));
        if (inward > MAX_BAD_SHARE * n)
            throw new BadInputException(file, String.format(java.util.Locale.ROOT,
                    "not a normal map: %.0f%% of the pixels point into the canvas (blue below half)", 100 * inward / n));
        return new NormalMap(w, h, xyz);
    }

    private static BufferedImage read(Path file) {
        if (!Files.isRegularFile(file)) throw new BadInputException(file, "no such image file");
        // ImageIO.read allocates whatever the header declares: check the size first
        int[] declared = ImageFiles.size(file);
        String tooBig = Sizes.problem(declared[0], declared[1]);
        if (tooBig != null) throw new BadInputException(file, "image header declares " + tooBig);
        BufferedImage image;
        try {
            image = ImageIO.read(file.toFile());
        } catch (IOException | RuntimeException e) {
            throw new BadInputException(file, "cannot decode the image: " + e.getMessage(), e);
        }
        if (image == null) throw new BadInputException(file, "not an image format TRePS can read (use PNG)");
        String problem = Sizes.problem(image.getWidth(), image.getHeight());
        if (problem != null) throw new BadInputException(file, problem);
        return image;
    }

    /**
     * Writes {@code image} as PNG to a temporary file beside {@code out}, then moves it into place, so a reader
     * never sees half a file. Refuses to replace any of {@code inputs}.
     */
    public static void writePng(RgbaImage image, Path out, Path... inputs) {
        Path target = out.toAbsolutePath().normalize();
        for (Path in : inputs)
            if (in != null && sameFile(in, target)) throw new BadInputException(out, "refusing to overwrite an input file");
        Path dir = target.getParent();
        if (!Files.isDirectory(dir)) throw new BadInputException(out, "the folder " + dir + " does not exist");
        BufferedImage b = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_ARGB);
        b.setRGB(0, 0, image.width(), image.height(), image.pixels(), 0, image.width());
        Path temp = null;
        try {
            temp = Files.createTempFile(dir, "." + target.getFileName(), ".tmp");
            if (!ImageIO.write(b, "png", temp.toFile())) throw new IOException("no PNG writer");
            Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            temp = null;
        } catch (IOException e) {
            throw new BadInputException(out, "cannot write the image: " + e.getMessage(), e);
        } finally {
            if (temp != null) try { Files.deleteIfExists(temp); } catch (IOException ignored) { /* best effort */ }
        }
    }

    private static boolean sameFile(Path in, Path target) {
        Path a = in.toAbsolutePath().normalize();
        if (a.equals(target)) return true;
        try {
            return Files.exists(a) && Files.exists(target) && Files.isSameFile(a, target);
        } catch (IOException e) {
            return false;
        }
    }
}
