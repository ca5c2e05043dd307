package org.treps.io;

import java.io.BufferedInputStream;
import java.io.Closeable;
import java.io.DataInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;
import org.treps.model.BadInputException;
import org.treps.model.Sizes;

/**
 * An 8-bit RGB PNG read from its file a row at a time, top to bottom, holding two rows: the same bytes as
 * {@link ImageFiles#readRgb8Png} (PngDecoder's own row filter code), for a canvas whose maps are too large to hold
 * decoded (a 16k painting's web page: 0.8 GB a map). Takes what PngDecoder takes: no palette, transparency key or ICC
 * profile, no interlacing; {@link #open} says null for any other file, which the caller then reads whole.
 */
public final class PngRgbRows implements Closeable {
    private final Path file;
    private final DataInputStream in;
    private final Inflater inflater = new Inflater();
    private final int width, height, stride;
    /** The row above (zeros before the first) and the row being read, each led by its filter byte. */
    private final byte[] rows;
    private byte[] chunk = new byte[1 << 16];
    private int chunkLeft, y;

    private PngRgbRows(Path file, DataInputStream in, int width, int height) {
        this.file = file;
        this.in = in;
        this.width = width;
        this.height = height;
        this.stride = 1 + 3 * width;
        this.rows = new byte[2 * stride];
    }

    /** The file positioned at its first image data, or null when it is not a PNG this reader takes (or cannot be read). */
    public static PngRgbRows open(Path file) {
        DataInputStream in = null;
        try {
            in = new DataInputStream(new BufferedInputStream(Files.newInputStream(file), 1 << 16));
            byte[] head = in.readNBytes(PngDecoder.HEADER_BYTES);
            int[] size = PngDecoder.headerSize(head);
            // 8 bits, RGB, deflate, standard filters, no interlacing
            if (size == null || head[24] != 8 || head[25] != 2 || head[28] != 0 || Sizes.problem(size[0], size[1]) != null) return closed(in);
            in.readInt();  // the header's CRC, not checked, as ImageIO does not
            PngRgbRows rows = new PngRgbRows(file, in, size[0], size[1]);
            while (true) {
                int length = in.readInt();
                String type = new String(in.readNBytes(4), StandardCharsets.ISO_8859_1);
                if (length < 0) return closed(in);
                // these change what ImageIO makes of the pixels: leave the file to it
                if (type.equals("PLTE") || type.equals("tRNS") || type.equals("iCCP") || type.equals("IEND")) return closed(in);
                if (type.equals("IDAT")) {
                    rows.chunkLeft = length;
                    return rows;
                }
                in.skipNBytes(length + 4L);
            }
        } catch (IOException | RuntimeException e) {
            return closed(in);
        }
    }

    private static PngRgbRows closed(InputStream in) {
        try {
            if (in != null) in.close();
        } catch (IOException ignored) {
            // nothing was read from it that matters
        }
        return null;
    }

    public int width() { return width; }
    public int height() { return height; }

    /**
     * Reads the next row's red, green and blue into {@code out[at .. at + 3 width)}; a damaged file is a BadInputException.
     * The file is closed after the last row.
     */
    public void next(byte[] out, int at) {
        if (y >= height) throw new IllegalStateException("all " + height + " rows were read");
        System.arraycopy(rows, stride, rows, 0, stride);
        try {
            int filled = 0;
            while (filled < stride) {
                int n = inflater.inflate(rows, stride + filled, stride - filled);
                filled += n;
                if (n > 0) continue;
                if (inflater.finished()) throw new BadInputException(file, "its image data end at row " + y + " of " + height);
                if (inflater.needsInput()) feed();
                else if (inflater.needsDictionary()) throw new BadInputException(file, "its image data ask for a dictionary");
            }
        } catch (DataFormatException e) {
            throw new BadInputException(file, "damaged image data at row " + y + " (" + e.getMessage() + ")", e);
        } catch (IOException e) {
            throw new BadInputException(file, "cannot read row " + y + " (" + e.getMessage() + ")", e);
        }
        try {
            PngDecoder.unfilterRow(rows, stride + 1, y == 0, 3 * width, 3);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(file, "row " + y + " has an unknown " + e.getMessage());
        }
        System.arraycopy(rows, stride + 1, out, at, 3 * width);
        if (++y == height) close();
    }

    /** Hands the inflater the next stretch of image data, from this IDAT chunk or the next. */
    private void feed() throws IOException {
        try {
            while (chunkLeft == 0) {
                in.readInt();  // the CRC of the chunk just read
                int length = in.readInt();
                String type = new String(in.readNBytes(4), StandardCharsets.ISO_8859_1);
                if (!type.equals("IDAT")) throw new BadInputException(file, "its image data end (at a " + type + " chunk) before row " + y + " of " + height);
                if (length < 0) throw new BadInputException(file, "a chunk of negative length");
                chunkLeft = length;
            }
            int n = in.read(chunk, 0, Math.min(chunk.length, chunkLeft));
            if (n < 0) throw new EOFException();
            chunkLeft -= n;
            inflater.setInput(chunk, 0, n);
        } catch (EOFException e) {
            throw new BadInputException(file, "the file ends before row " + y + " of " + height);
        }
    }

    @Override public void close() {
        inflater.end();
        closed(in);
    }
}
