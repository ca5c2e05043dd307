package org.treps.io;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;
import java.util.zip.Adler32;
import java.util.zip.CRC32;
import java.util.zip.Deflater;

/**
 * Writes gray, RGB and RGBA PNGs of 8 or 16 bits a sample with the rows deflated in parallel bands, the way pigz
 * does: each band is compressed on its own and ends on a byte boundary, so the bands join into one
 * valid zlib stream. Each row gets the filter (None, Sub, Up or Paeth) whose residuals look smallest. ImageIO took 3 to 5 times as long for the same
 * pixels (it tries every filter on every row, on one thread). The pixels read back are the same as
 * ever: only the compressed bytes differ.
 */
public final class PngEncoder {
    /** zlib level 3: levels 1 to 6 made files within 2% of each other here, 6 cost 15% more CPU than 3. */
    private static final int LEVEL = 3;
    /**
     * A band whose filtered bytes are less than this share zeros is Huffman-coded alone, without LZ77
     * matching: the maps (5 to 26% zeros) came out 4 to 10% smaller and deflated 3 to 5 times faster
     * (the 4096² normal map: 39.4 MB → 37.6 MB). Flat areas, mostly zeros after filtering, still get
     * the matches that shrink them a thousandfold.
     */
    private static final double LZ_ZERO_SHARE = 0.4;
    /** The filter of a row is chosen from every this-many-th of its bytes. */
    private static final int SAMPLE_STEP = 4;
    /** Rows are cut into bands of about this many bytes; each band is one task. */
    private static final int BAND_BYTES = 1 << 20;

    private PngEncoder() {}

    /** The image, {@code channels} samples per pixel of {@code bytesPerSample} bytes (big-endian), row by row. */
    public record Pixels(int width, int height, int channels, int bytesPerSample, byte[] samples) {
        public Pixels {
            if (channels != 1 && channels != 3 && channels != 4) throw new IllegalArgumentException("channels " + channels);
            if (bytesPerSample != 1 && bytesPerSample != 2) throw new IllegalArgumentException("bytes " + bytesPerSample);
            if (samples.length != (long) width * height * channels * bytesPerSample) throw new IllegalArgumentException("sample count");
        }

        int rowBytes() { return width * channels * bytesPerSample; }
        int bytesPerPixel() { return channels * bytesPerSample; }
    }

    /** Writes {@code pixels} with {@code text} as tEXt entries (keyword → Latin-1 value), in order. */
    public static void write(Pixels pixels, Map<String, String> text, OutputStream out) throws IOException {
        write(pixels, text, out, false);
    }

    /**
     * As {@link #write(Pixels, Map, OutputStream)}; {@code smallest} trades time for bytes, for a file that travels
     * (a web page's maps): zlib level 9 with LZ77 matching on every band.
     */
    public static void write(Pixels pixels, Map<String, String> text, OutputStream out, boolean smallest) throws IOException {
        write(pixels, text, out, smallest ? Deflater.BEST_COMPRESSION : 0);
    }

    /**
     * For a file that travels, at zlib level {@code travelLevel} with LZ77 matching on every band (1 to 9; 0: this
     * class's own level and strategy, as {@link #write(Pixels, Map, OutputStream)}). Level 6 made a 4096x4096 web
     * page's tiles in 14 s and 15.7 MB, level 9 in 127 s and 13.2 MB (web.WebExport, docs/performance.md).
     */
    public static void write(Pixels pixels, Map<String, String> text, OutputStream out, int travelLevel) throws IOException {
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        byte[] ihdr = new byte[13];
        putInt(ihdr, 0, pixels.width());
        putInt(ihdr, 4, pixels.height());
        ihdr[8] = (byte) (8 * pixels.bytesPerSample());
        ihdr[9] = (byte) (switch (pixels.channels()) { case 1 -> 0; case 3 -> 2; default -> 6; });
        chunk(out, "IHDR", ihdr);
        for (Map.Entry<String, String> e : text.entrySet()) {
            ByteArrayOutputStream t = new ByteArrayOutputStream();
            t.write(e.getKey().getBytes(StandardCharsets.ISO_8859_1));
            t.write(0);
            t.write(e.getValue().getBytes(StandardCharsets.ISO_8859_1));
            chunk(out, "tEXt", t.toByteArray());
        }
        int rowsPerBand = Math.max(1, BAND_BYTES / Math.max(1, pixels.rowBytes()));
        int bands = (pixels.height() + rowsPerBand - 1) / rowsPerBand;
        Band[] done = new Band[bands];
        IntStream.range(0, bands).parallel().forEach(b -> done[b] = band(pixels, b * rowsPerBand,
                Math.min(pixels.height(), (b + 1) * rowsPerBand), b == bands - 1, travelLevel));
        out.write(chunkHeader(2, "IDAT"));
        byte[] zlibHeader = {0x78, (byte) 0x9C};
        CRC32 crc = new CRC32();
        crc.update("IDAT".getBytes(StandardCharsets.ISO_8859_1));
        crc.update(zlibHeader);
        out.write(zlibHeader);
        chunkEnd(out, crc);
        long adler = 1;
        for (Band b : done) {
            for (byte[] part : b.deflated) {
                out.write(chunkHeader(part.length, "IDAT"));
                crc.reset();
                crc.update("IDAT".getBytes(StandardCharsets.ISO_8859_1));
                crc.update(part);
                out.write(part);
                chunkEnd(out, crc);
            }
            adler = combineAdler(adler, b.adler, b.length);
        }
        byte[] trailer = new byte[4];
        putInt(trailer, 0, (int) adler);
        chunk(out, "IDAT", trailer);
        chunk(out, "IEND", new byte[0]);
    }

    /** One band's compressed bytes (in pieces), and the Adler-32 and length of its filtered rows. */
    private record Band(List<byte[]> deflated, long adler, long length) {}

    private static Band band(Pixels p, int y0, int y1, boolean last, int travelLevel) {
        int rowBytes = p.rowBytes(), bpp = p.bytesPerPixel();
        byte[] filtered = new byte[(y1 - y0) * (1 + rowBytes)];
        byte[] s = p.samples();
        long zeros = 0;
        for (int y = y0, o = 0; y < y1; y++) {
            int row = y * rowBytes, prev = y > 0 ? (y - 1) * rowBytes : -1;
            int best = bestFilter(s, row, prev, rowBytes, bpp);
            filtered[o++] = (byte) (best == 3 ? 4 : best);  // PNG numbers Paeth 4 (Average, 3, is not tried)
            zeros += filterRow(best, s, row, prev, rowBytes, bpp, filtered, o);
            o += rowBytes;
        }
        Adler32 adler = new Adler32();
        adler.update(filtered);
        Deflater deflater = new Deflater(travelLevel > 0 ? travelLevel : LEVEL, true);
        if (travelLevel == 0 && zeros < filtered.length * LZ_ZERO_SHARE) deflater.setStrategy(Deflater.HUFFMAN_ONLY);
        List<byte[]> out = new ArrayList<>();
        try {
            deflater.setInput(filtered);
            if (last) deflater.finish();
            byte[] buf = new byte[1 << 18];
            while (true) {
                int n = deflater.deflate(buf, 0, buf.length, last ? Deflater.NO_FLUSH : Deflater.SYNC_FLUSH);
                if (n > 0) out.add(java.util.Arrays.copyOf(buf, n));
                // needsInput: the first call after a change of strategy may return having only switched it
                if (last ? deflater.finished() : n < buf.length && deflater.needsInput()) break;
            }
        } finally {
            deflater.end();
        }
        return new Band(out, adler.getValue(), filtered.length);
    }

    /**
     * Of filters None, Sub, Up and Paeth, the one whose residuals on this row, read as signed bytes, sum
     * smallest (libpng's heuristic). Noisy normal maps come out best unfiltered, smooth height maps with
     * Up or Paeth. Only sums, over every {@value #SAMPLE_STEP}th byte, which picks the same filter as all
     * of them on nearly every row of the maps at a quarter of the cost; the chosen filter alone is written
     * afterwards.
     */
    private static int bestFilter(byte[] s, int row, int prev, int n, int bpp) {
        long sNone = 0, sSub = 0, sUp = 0, sPae = 0;
        for (int i = 0; i < n; i += SAMPLE_STEP) {
            int x = s[row + i] & 0xFF;
            int a = i >= bpp ? s[row + i - bpp] & 0xFF : 0;
            int b = prev >= 0 ? s[prev + i] & 0xFF : 0;
            int c = i >= bpp && prev >= 0 ? s[prev + i - bpp] & 0xFF : 0;
            sNone += Math.abs((byte) x);
            sSub += Math.abs((byte) (x - a));
            sUp += Math.abs((byte) (x - b));
            sPae += Math.abs((byte) (x - PngDecoder.paeth(a, b, c)));
        }
        int best = 0;
        long min = sNone;
        if (sSub < min) { min = sSub; best = 1; }
        if (sUp < min) { min = sUp; best = 2; }
        if (sPae < min) best = 3;
        return best;
    }

    /** Writes the row under filter {@code f} (0 None, 1 Sub, 2 Up, 3 Paeth) at {@code out[o..]}; returns its zero bytes. */
    private static int filterRow(int f, byte[] s, int row, int prev, int n, int bpp, byte[] out, int o) {
        int zeros = 0;
        for (int i = 0; i < n; i++) {
            int x = s[row + i] & 0xFF;
            int a = i >= bpp ? s[row + i - bpp] & 0xFF : 0;
            int b = prev >= 0 ? s[prev + i] & 0xFF : 0;
            byte r = switch (f) {
                case 0 -> (byte) x;
                case 1 -> (byte) (x - a);
                case 2 -> (byte) (x - b);
                default -> (byte) (x - PngDecoder.paeth(a, b, i >= bpp && prev >= 0 ? s[prev + i - bpp] & 0xFF : 0));
            };
            out[o + i] = r;
            if (r == 0) zeros++;
        }
        return zeros;
    }

    /** zlib's adler32_combine: the Adler-32 of A then B from those of A and B and B's length. */
    static long combineAdler(long adlerA, long adlerB, long lengthB) {
        final long base = 65521;
        long rem = lengthB % base;
        long sum1 = adlerA & 0xFFFF;
        long sum2 = rem * sum1 % base;
        sum1 += (adlerB & 0xFFFF) + base - 1;
        sum2 += ((adlerA >> 16) & 0xFFFF) + ((adlerB >> 16) & 0xFFFF) + base - rem;
        if (sum1 >= base) sum1 -= base;
        if (sum1 >= base) sum1 -= base;
        if (sum2 >= base << 1) sum2 -= base << 1;
        if (sum2 >= base) sum2 -= base;
        return sum1 | sum2 << 16;
    }

    private static void chunk(OutputStream out, String type, byte[] data) throws IOException {
        out.write(chunkHeader(data.length, type));
        out.write(data);
        CRC32 crc = new CRC32();
        crc.update(type.getBytes(StandardCharsets.ISO_8859_1));
        crc.update(data);
        chunkEnd(out, crc);
    }

    private static byte[] chunkHeader(int length, String type) {
        byte[] h = new byte[8];
        putInt(h, 0, length);
        System.arraycopy(type.getBytes(StandardCharsets.ISO_8859_1), 0, h, 4, 4);
        return h;
    }

    private static void chunkEnd(OutputStream out, CRC32 crc) throws IOException {
        byte[] c = new byte[4];
        putInt(c, 0, (int) crc.getValue());
        out.write(c);
    }

    private static void putInt(byte[] d, int p, int v) {
        d[p] = (byte) (v >>> 24);
        d[p + 1] = (byte) (v >>> 16);
        d[p + 2] = (byte) (v >>> 8);
        d[p + 3] = (byte) v;
    }
}
