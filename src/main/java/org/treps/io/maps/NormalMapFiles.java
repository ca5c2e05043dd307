package org.treps.io.maps;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Locale;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.ImageOutputStream;
import org.treps.filters.NormalMapFilter.YAxis;
import org.treps.io.AtomicFiles;
import org.treps.io.ImageFiles;
import org.treps.model.BadInputException;
import org.treps.model.NormalMap;
import org.w3c.dom.Node;

/**
 * Normal maps as RGB images: channel c = round((n + 1) / 2 * 255), so flat (0,0,1) is (128,128,255).
 * The Y convention (up = OpenGL, down = DirectX, where green is flipped) goes into a PNG tEXt entry
 * {@value #Y_KEYWORD} and into the file name the CLI suggests ({@code _normal_gl}, {@code _normal_dx}).
 * Imports undo the flip when that entry says down, and refuse images whose pixels are not unit normals.
 */
public final class NormalMapFiles {
    public static final String Y_KEYWORD = "NormalY";
    /** A pixel is "far from unit length" when its decoded length is off by more than this. */
    static final double LENGTH_TOLERANCE = 0.15;
    /** The share of far-off or inward pixels above which an image is refused. */
    static final double MAX_BAD_SHARE = 0.05;

    private NormalMapFiles() {}

    /** "painting_normal_gl.png" or "painting_normal_dx.png" next to {@code base} (its extension dropped). */
    public static Path suggestName(Path base, YAxis y) {
        String name = base.getFileName().toString();
        int dot = name.lastIndexOf('.');
        if (dot > 0) name = name.substring(0, dot);
        return base.resolveSibling(name + (y == YAxis.UP ? "_normal_gl" : "_normal_dx") + ".png");
    }

    /** Writes {@code map} (+y up) in convention {@code y}, atomically; never over one of {@code inputs}. */
    public static void write(NormalMap map, Path target, YAxis y, Path... inputs) {
        MapFormat format = MapFormat.of(target);
        BufferedImage img = toImage(map, y);
        AtomicFiles.write(target, temp -> {
            if (format == MapFormat.PNG) writePngWithConvention(img, temp, y);
            else if (!ImageIO.write(img, format.imageIoName, temp.toFile())) throw new IOException("no " + format + " writer for RGB");
        }, inputs);
    }

    static BufferedImage toImage(NormalMap map, YAxis y) {
        int w = map.width(), h = map.height();
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        float[] n = map.data();
        int[] rgb = new int[w * h];
        float sy = y == YAxis.UP ? 1f : -1f;
        for (int i = 0; i < rgb.length; i++)
            rgb[i] = encode(n[3 * i]) << 16 | encode(sy * n[3 * i + 1]) << 8 | encode(n[3 * i + 2]);
        img.setRGB(0, 0, w, h, rgb, 0, w);
        return img;
    }

    static int encode(float v) {
        int c = Math.round((v + 1) * 127.5f);
        return c < 0 ? 0 : Math.min(c, 255);
    }

    private static void writePngWithConvention(BufferedImage img, Path temp, YAxis y) throws IOException {
        ImageWriter writer = ImageIO.getImageWritersByFormatName("png").next();
        // a new file gets the user's usual permissions; the temp file was created owner-only
        Files.delete(temp);
        try (ImageOutputStream out = ImageIO.createImageOutputStream(temp.toFile())) {
            IIOMetadata meta = writer.getDefaultImageMetadata(ImageTypeSpecifier.createFromRenderedImage(img), null);
            IIOMetadataNode text = new IIOMetadataNode("tEXt");
            text.appendChild(entry(Y_KEYWORD, y.name().toLowerCase(Locale.ROOT)));
            text.appendChild(entry("Comment", y == YAxis.UP
                    ? "TRePS normal map: +Y up (OpenGL), RGB = (n + 1) / 2"
                    : "TRePS normal map: +Y down (DirectX), RGB = (n + 1) / 2"));
            IIOMetadataNode root = new IIOMetadataNode("javax_imageio_png_1.0");
            root.appendChild(text);
            meta.mergeTree("javax_imageio_png_1.0", root);
            writer.setOutput(out);
            writer.write(new IIOImage(img, null, meta));
        } finally {
            writer.dispose();
        }
    }

    private static IIOMetadataNode entry(String keyword, String value) {
        IIOMetadataNode e = new IIOMetadataNode("tEXtEntry");
        e.setAttribute("keyword", keyword);
        e.setAttribute("value", value);
        return e;
    }

    /** The convention recorded in a PNG's tEXt entry, or null when the file records none. */
    public static YAxis recordedConvention(Path file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(Files.newInputStream(file))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) return null;
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, false);
                IIOMetadata meta = reader.getImageMetadata(0);
                if (meta == null || !java.util.Arrays.asList(meta.getMetadataFormatNames()).contains("javax_imageio_png_1.0")) return null;
                return find(meta.getAsTree("javax_imageio_png_1.0"));
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    private static YAxis find(Node node) {
        if ("tEXtEntry".equals(node.getNodeName()) && node instanceof IIOMetadataNode e && Y_KEYWORD.equals(e.getAttribute("keyword"))) {
            String v = e.getAttribute("value").trim().toLowerCase(Locale.ROOT);
            if (v.startsWith("up")) return YAxis.UP;
            if (v.startsWith("down")) return YAxis.DOWN;
        }
        for (Node c = node.getFirstChild(); c != null; c = c.getNextSibling()) {
            YAxis y = find(c);
            if (y != null) return y;
        }
        return null;
    }

    /**
     * Imports a normal map for a painting of {@code width x height}. Its Y convention is the one its PNG
     * records, else {@code assumed}. Refuses a map of another size, and an image that is not a normal map:
     * more than 5% of the pixels decode to vectors whose length is off 1 by more than 15%, or point into
     * the canvas (z < 0). The message says which check failed.
     */
    public static NormalMap read(Path file, int width, int height, YAxis assumed) {
        int[] size = ImageFiles.size(file);
        if (size[0] != width || size[1] != height)
            throw new BadInputException(file, "normal map is " + size[0] + "x" + size[1] + " but the painting is " + width + "x" + height);
        YAxis recorded = recordedConvention(file);
        YAxis y = recorded != null ? recorded : assumed;
        int[] argb = ImageFiles.read(file).pixels();
        float[] xyz = new float[3 * argb.length];
        float sy = y == YAxis.UP ? 1f : -1f;
        long farOff = 0, inward = 0;
        for (int i = 0; i < argb.length; i++) {
            int p = argb[i];
            float nx = decode((p >> 16) & 0xFF), ny = decode((p >> 8) & 0xFF), nz = decode(p & 0xFF);
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (Math.abs(len - 1) > LENGTH_TOLERANCE) farOff++;
            if (nz < 0) inward++;
            if (len < 1e-6) {
                nx = 0;
                ny = 0;
                nz = 1;
                len = 1;
            }
            xyz[3 * i] = (float) (nx / len);
            xyz[3 * i + 1] = (float) (sy * ny / len);
            xyz[3 * i + 2] = (float) (nz / len);
        }
        double n = argb.length;
        if (farOff > MAX_BAD_SHARE * n)
            throw new BadInputException(file, String.format(Locale.ROOT,
                    "not a normal map: %.0f%% of the pixels decode to vectors whose length is far from 1 (unit-length check failed)", 100 * farOff / n));
        if (inward > MAX_BAD_SHARE * n)
            throw new BadInputException(file, String.format(Locale.ROOT,
                    "not a normal map: %.0f%% of the pixels point into the canvas, blue below 128 (direction check failed)", 100 * inward / n));
        return new NormalMap(width, height, xyz);
    }

    static float decode(int c) {
        return c / 127.5f - 1f;
    }
}
