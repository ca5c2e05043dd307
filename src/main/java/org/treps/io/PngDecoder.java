package org.treps.io;

import java.nio.charset.StandardCharsets;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;
import org.treps.model.DeepImage;
import org.treps.model.RgbaImage;
import org.treps.model.Sizes;

/**
 * Decodes the PNGs TRePS meets most, 8-bit gray, gray + alpha, RGB and RGBA without interlacing, into
 * straight ARGB in one pass: the whole image is inflated at once and unfiltered in place. Against ImageIO
 * followed by the direct raster conversion ({@link RasterPixels}) it decodes and converts an atlas page in
 * 60-100 ms instead of 90-210 ms, and a 4096² gray PNG in the same ~240 ms (docs/performance.md, "What each
 * lever gave").
 * A 16-bit gray PNG (what `treps build --bits 16` writes, and the usual height map) is decoded to its
 * samples ({@link #decodeGray16}): ImageIO took 1.3 s of CPU for a 4096² one, most of a `treps mesh` of it.
 * Everything else (palettes, transparency keys, ICC profiles, other 16-bit layouts, interlaced, and any file
 * that looks damaged) returns null, and the caller decodes it with ImageIO as before, errors included, so
 * the pixels of every file are those ImageIO would give (tests compare the two).
 */
final class PngDecoder {
    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

    private PngDecoder() {}

    static boolean isPng(byte[] data) {
        if (data.length < SIGNATURE.length) return false;
        for (int i = 0; i < SIGNATURE.length; i++) if (data[i] != SIGNATURE[i]) return false;
        return true;
    }

    /** Bytes {@link #headerSize} needs: the signature and the IHDR chunk up to its data's end. */
    static final int HEADER_BYTES = 8 + 8 + 13;

    /**
     * Width and height from the first {@link #HEADER_BYTES} of a PNG whose IHDR passes every check ImageIO's
     * PNG reader makes of it (length, type, sizes, depth and colour type, methods); null otherwise, and
     * ImageIO reads the header and names the problem. A `build` then initialises no ImageIO (its plugin
     * registry and AWT's toolkit, ~20 ms) just to learn the colour image's size.
     */
    static int[] headerSize(byte[] head) {
        if (head.length < HEADER_BYTES || !isPng(head) || readInt(head, 8) != 13) return null;
        if (!new String(head, 12, 4, StandardCharsets.ISO_8859_1).equals("IHDR")) return null;
        int w = readInt(head, 16), h = readInt(head, 20);
        int depth = head[24], colour = head[25], compression = head[26], filter = head[27], interlace = head[28];
        if (w <= 0 || h <= 0 || compression != 0 || filter != 0 || (interlace != 0 && interlace != 1)) return null;
        boolean depthOk = switch (colour) {
            case 0 -> depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
            case 3 -> depth == 1 || depth == 2 || depth == 4 || depth == 8;
            case 2, 4, 6 -> depth == 8 || depth == 16;
            default -> false;
        };
        return depthOk ? new int[] {w, h} : null;
    }

    /** The image, or null when this decoder does not take the file (ImageIO then does). */
    static RgbaImage decode(byte[] data) {
        Inflated in = inflate(data, 8, false);
        if (in == null) return null;
        return toArgb(unfilter(in.raw, in.w, in.h, in.channels), in.w, in.h, in.channels);
    }

    /**
     * An 8-bit RGB PNG's samples as unfiltered rows, each still led by its filter byte (row y's pixel x at
     * {@code y * (1 + 3w) + 1 + 3x}); null for any other layout. The photometric fit reads its photos this way:
     * no ARGB image to build and convert again.
     */
    static RgbRows decodeRgb8(byte[] data) {
        Inflated in = inflate(data, 8, false);
        if (in == null || in.channels != 3) return null;
        return new RgbRows(in.w, in.h, unfilter(in.raw, in.w, in.h, 3));
    }

    /** Unfiltered 8-bit RGB rows of {@code 1 + 3 width} bytes, the first of each the (spent) filter type. */
    record RgbRows(int width, int height, byte[] rows) {}

    /**
     * The samples of a 16-bit gray PNG without alpha (0..65535, rows top to bottom, as ImageIO's raster holds
     * them), or null for any other file (ImageIO then reads it).
     */
    static DeepImage decodeGray16(byte[] data) {
        Inflated in = inflate(data, 16, true);
        if (in == null) return null;
        byte[] raw = unfilter(in.raw, in.w, in.h, 2);
        char[] samples = new char[in.w * in.h];
        int stride = 1 + 2 * in.w;
        for (int y = 0; y < in.h; y++)
            for (int x = 0, i = y * stride + 1, o = y * in.w; x < in.w; x++, i += 2, o++) samples[o] = (char) ((raw[i] & 0xFF) << 8 | (raw[i + 1] & 0xFF));
        return new DeepImage(in.w, in.h, 1, samples);
    }

    /** A PNG's rows, still filtered: {@code channels} samples of {@code depth} bits a pixel, each row led by its filter byte. */
    private record Inflated(int w, int h, int depth, int channels, byte[] raw) {}

    /** The rows of a PNG of {@code depth} bits a sample (and gray without alpha when {@code grayOnly}); null for any other, before inflating it. */
    private static Inflated inflate(byte[] data, int depth, boolean grayOnly) {
        if (!isPng(data)) return null;
        try {
            return inflateChunks(data, depth, grayOnly);
        } catch (RuntimeException | DataFormatException e) {
            return null;  // damaged: ImageIO names the problem
        }
    }

    private static Inflated inflateChunks(byte[] data, int depth, boolean grayOnly) throws DataFormatException {
        int pos = SIGNATURE.length;
        int w = -1, h = -1, channels = 0;
        byte[] raw = null;
        int filled = 0;
        Inflater inflater = new Inflater();
        try {
            while (pos + 8 <= data.length) {
                int length = readInt(data, pos);
                String type = new String(data, pos + 4, 4, StandardCharsets.ISO_8859_1);
                int body = pos + 8;
                if (length < 0 || body + (long) length + 4 > data.length) return null;
                switch (type) {
                    case "IHDR" -> {
                        if (length != 13) return null;
                        w = readInt(data, body);
                        h = readInt(data, body + 4);
                        int colour = data[body + 9], interlace = data[body + 12];
                        if (data[body + 8] != depth || (grayOnly && colour != 0) || interlace != 0 || data[body + 10] != 0 || data[body + 11] != 0)
                            return null;
                        channels = switch (colour) {
                            case 0 -> 1;
                            case 4 -> 2;
                            case 2 -> 3;
                            case 6 -> 4;
                            default -> 0;
                        };
                        if (channels == 0 || Sizes.problem(w, h) != null) return null;
                        raw = new byte[Math.multiplyExact(h, 1 + w * channels * (depth / 8))];
                    }
                    // these change what ImageIO makes of the pixels: leave the file to it
                    case "PLTE", "tRNS", "iCCP" -> { return null; }
                    case "IDAT" -> {
                        if (raw == null) return null;
                        inflater.setInput(data, body, length);
                        while (!inflater.needsInput() && !inflater.finished() && filled < raw.length) {
                            int n = inflater.inflate(raw, filled, raw.length - filled);
                            if (n == 0) break;
                            filled += n;
                        }
                    }
                    case "IEND" -> {
                        if (raw == null || filled != raw.length) return null;
                        return new Inflated(w, h, depth, channels, raw);
                    }
                    default -> { }
                }
                pos = body + length + 4;  // the CRC is not checked, as ImageIO does not
            }
            return null;  // no IEND: truncated
        } finally {
            inflater.end();
        }
    }

    /** Undoes the per-row filters in place, {@code bpp} bytes a pixel; returns the buffer (each row still led by its filter byte). */
    private static byte[] unfilter(byte[] raw, int w, int h, int bpp) {
        int stride = 1 + w * bpp;
        // a row a call: the JIT compiles the row's loops once, where a loop over all rows had it compile them again on stack
        int n = w * bpp;
        for (int y = 0; y < h; y++) {
            int row = y * stride + 1;
            if (bpp == 3 && y > 0 && y + 1 < h && raw[row - 1] == 4 && raw[row + stride - 1] == 4 && w > 1) {
                paethRgbPair(raw, row, stride, n);
                y++;
            } else {
                unfilterRow(raw, row, y == 0, n, bpp);
            }
        }
        return raw;
    }

    /**
     * Two Paeth rows of 8-bit RGB at once, the lower one pixel behind the upper: each pixel waits on its left neighbour
     * (a chain of about ten operations a pixel), so one row alone leaves the CPU's other units idle; the lower row's
     * pixel needs only the upper row's pixels above and above-left, which are done by then. Same bytes as
     * {@link #paethRgb} row after row.
     */
    private static void paethRgbPair(byte[] raw, int row, int stride, int n) {
        int prev = row - stride, next = row + stride;
        // upper row: its first pixel is paeth(0, b, 0) = b
        int a0 = (raw[row] + raw[prev]) & 0xFF, a1 = (raw[row + 1] + raw[prev + 1]) & 0xFF, a2 = (raw[row + 2] + raw[prev + 2]) & 0xFF;
        raw[row] = (byte) a0; raw[row + 1] = (byte) a1; raw[row + 2] = (byte) a2;
        int c0 = raw[prev] & 0xFF, c1 = raw[prev + 1] & 0xFF, c2 = raw[prev + 2] & 0xFF;
        // lower row's first pixel: above it is the upper row's, just done
        int d0 = (raw[next] + a0) & 0xFF, d1 = (raw[next + 1] + a1) & 0xFF, d2 = (raw[next + 2] + a2) & 0xFF;
        raw[next] = (byte) d0; raw[next + 1] = (byte) d1; raw[next + 2] = (byte) d2;
        int e0 = a0, e1 = a1, e2 = a2;   // the upper row's pixel above-left of the lower row's next
        for (int i = 3; i + 2 < n; i += 3) {
            int b0 = raw[prev + i] & 0xFF, b1 = raw[prev + i + 1] & 0xFF, b2 = raw[prev + i + 2] & 0xFF;
            a0 = (raw[row + i] + paeth(a0, b0, c0)) & 0xFF;
            a1 = (raw[row + i + 1] + paeth(a1, b1, c1)) & 0xFF;
            a2 = (raw[row + i + 2] + paeth(a2, b2, c2)) & 0xFF;
            raw[row + i] = (byte) a0; raw[row + i + 1] = (byte) a1; raw[row + i + 2] = (byte) a2;
            c0 = b0; c1 = b1; c2 = b2;
            // the lower row's pixel i: above it a (just done), above-left e
            d0 = (raw[next + i] + paeth(d0, a0, e0)) & 0xFF;
            d1 = (raw[next + i + 1] + paeth(d1, a1, e1)) & 0xFF;
            d2 = (raw[next + i + 2] + paeth(d2, a2, e2)) & 0xFF;
            raw[next + i] = (byte) d0; raw[next + i + 1] = (byte) d1; raw[next + i + 2] = (byte) d2;
            e0 = a0; e1 = a1; e2 = a2;
        }
    }

    /** Undoes the filter of the row at {@code row} ({@code n} bytes, its filter byte just before it, the row above at {@code row - n - 1}). */
    static void unfilterRow(byte[] raw, int row, boolean top, int n, int bpp) {
        int prev = row - n - 1;
        int filter = raw[row - 1];
        // the first row has a zero row above it: Up is None, Average and Paeth lean on the left alone
        if (top && filter == 2) filter = 0;
        if (top && filter == 4) filter = 1;
        switch (filter) {
            case 0 -> { }
            case 1 -> { for (int i = bpp; i < n; i++) raw[row + i] += raw[row + i - bpp]; }
            case 2 -> { for (int i = 0; i < n; i++) raw[row + i] += raw[prev + i]; }
            case 3 -> {
                if (top) {
                    for (int i = bpp; i < n; i++) raw[row + i] += (byte) ((raw[row + i - bpp] & 0xFF) >>> 1);
                } else {
                    for (int i = 0; i < bpp; i++) raw[row + i] += (byte) ((raw[prev + i] & 0xFF) >>> 1);
                    for (int i = bpp; i < n; i++) raw[row + i] += (byte) (((raw[row + i - bpp] & 0xFF) + (raw[prev + i] & 0xFF)) >>> 1);
                }
            }
            case 4 -> {
                for (int i = 0; i < bpp; i++) raw[row + i] += raw[prev + i];  // paeth(0, b, 0) = b
                if (bpp == 3) paethRgb(raw, row, prev, n);
                else for (int i = bpp; i < n; i++)
                    raw[row + i] += (byte) paeth(raw[row + i - bpp] & 0xFF, raw[prev + i] & 0xFF, raw[prev + i - bpp] & 0xFF);
            }
            default -> throw new IllegalArgumentException("filter type " + filter);
        }
    }

    /**
     * Paeth on an 8-bit RGB row with the left and upper-left pixels kept in registers: byte by byte, each sample
     * waited on the store of the one three bytes before (a photo's rows are nearly all Paeth-filtered).
     */
    private static void paethRgb(byte[] raw, int row, int prev, int n) {
        int a0 = raw[row] & 0xFF, a1 = raw[row + 1] & 0xFF, a2 = raw[row + 2] & 0xFF;
        int c0 = raw[prev] & 0xFF, c1 = raw[prev + 1] & 0xFF, c2 = raw[prev + 2] & 0xFF;
        for (int i = 3; i + 2 < n; i += 3) {
            int b0 = raw[prev + i] & 0xFF, b1 = raw[prev + i + 1] & 0xFF, b2 = raw[prev + i + 2] & 0xFF;
            a0 = (raw[row + i] + paeth(a0, b0, c0)) & 0xFF;
            a1 = (raw[row + i + 1] + paeth(a1, b1, c1)) & 0xFF;
            a2 = (raw[row + i + 2] + paeth(a2, b2, c2)) & 0xFF;
            raw[row + i] = (byte) a0; raw[row + i + 1] = (byte) a1; raw[row + i + 2] = (byte) a2;
            c0 = b0; c1 = b1; c2 = b2;
        }
    }

    /**
     * The Paeth predictor without branches: on photographs the three-way choice is a coin toss for the branch
     * predictor, and photos saved by PIL or libpng filter nearly every row with Paeth (a capture's 24 photos: a tenth
     * of its CPU). pa = |p - a| = |b - c| and so on; the masks are -1 where a comparison fails.
     */
    static int paeth(int a, int b, int c) {
        int pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - c - c);
        int notA = ((pb - pa) | (pc - pa)) >> 31, notB = (pc - pb) >> 31;
        int bOrC = (b & ~notB) | (c & notB);
        return (a & ~notA) | (bOrC & notA);
    }

    private static RgbaImage toArgb(byte[] raw, int w, int h, int channels) {
        int[] argb = new int[w * h];
        int stride = 1 + w * channels;
        for (int y = 0; y < h; y++) {
            int i = y * stride + 1, o = y * w, end = o + w;
            switch (channels) {
                case 1 -> { for (; o < end; o++, i++) { int v = raw[i] & 0xFF; argb[o] = 0xFF000000 | v << 16 | v << 8 | v; } }
                case 2 -> {
                    for (; o < end; o++, i += 2) { int v = raw[i] & 0xFF; argb[o] = (raw[i + 1] & 0xFF) << 24 | v << 16 | v << 8 | v; }
                }
                case 3 -> {
                    for (; o < end; o++, i += 3) argb[o] = 0xFF000000 | (raw[i] & 0xFF) << 16 | (raw[i + 1] & 0xFF) << 8 | (raw[i + 2] & 0xFF);
                }
                default -> {
                    for (; o < end; o++, i += 4)
                        argb[o] = (raw[i + 3] & 0xFF) << 24 | (raw[i] & 0xFF) << 16 | (raw[i + 1] & 0xFF) << 8 | (raw[i + 2] & 0xFF);
                }
            }
        }
        return new RgbaImage(w, h, argb);
    }

    private static int readInt(byte[] d, int p) {
        return (d[p] & 0xFF) << 24 | (d[p + 1] & 0xFF) << 16 | (d[p + 2] & 0xFF) << 8 | (d[p + 3] & 0xFF);
    }
}
