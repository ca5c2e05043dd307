package org.treps.rti;

import java.io.BufferedOutputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.stream.IntStream;
import org.treps.io.AtomicFiles;
import org.treps.model.RgbaImage;
import org.treps.render.Light;

/**
 * A PTM 1.2 LRGB file as RTIViewer reads it (docs/rti.md): an ASCII header of LF-terminated lines, then
 * six coefficient bytes per pixel and three colour bytes per pixel, both from the bottom scanline up.
 * RTIViewer decodes coefficient k as {@code (int) ((byte − bias_k) · scale_k)} and shows
 * {@code RGB · L / 255} with {@code L = a0·lu² + a1·lv² + a2·lu·lv + a3·lu + a4·lv + a5}, so L is in 0..255
 * units and, because of the integer cast, a scale below 1 gains nothing: scales are 1 unless a coefficient
 * spans more than 255.
 */
public record PtmFile(int width, int height, double[] scales, int[] biases, byte[] coefficients, byte[] rgb) {
    /** Where RTIViewer's a0..a5 sit in {@link RtiBasis#PTM}'s order (1, x, y, x², xy, y²). */
    private static final int[] FROM_BASIS = {3, 5, 4, 1, 2, 0};

    /** Quantises an LRGB PTM fit. */
    public static PtmFile of(RtiFit.Result fit) {
        if (fit.basis() != RtiBasis.PTM || fit.colour() != RtiFit.Colour.LRGB)
            throw new IllegalArgumentException("a PTM file holds an LRGB PTM fit, not " + fit.basis() + " " + fit.colour());
        int w = fit.width(), h = fit.height(), n = w * h;
        double[] scales = new double[6];
        int[] biases = new int[6];
        for (int k = 0; k < 6; k++) {
            float[] plane = fit.planes()[3 + FROM_BASIS[k]];
            double min = 0, max = 0;   // the range always includes 0, so a flat 0 stays exactly 0
            for (float v : plane) { min = Math.min(min, 255 * v); max = Math.max(max, 255 * v); }
            scales[k] = Math.max(1, (max - min) / 255);
            biases[k] = (int) Math.min(255, Math.max(0, Math.round(-min / scales[k])));
        }
        byte[] coeff = new byte[6 * n], rgb = new byte[3 * n];
        IntStream.range(0, h).parallel().forEach(y -> {
            int fileRow = h - 1 - y;   // bottom scanline first
            for (int x = 0; x < w; x++) {
                int i = y * w + x, o = fileRow * w + x;
                for (int k = 0; k < 6; k++)
                    coeff[6 * o + k] = (byte) quantise(255 * fit.planes()[3 + FROM_BASIS[k]][i], scales[k], biases[k]);
                for (int c = 0; c < 3; c++) rgb[3 * o + c] = (byte) Psnr.toByte(fit.planes()[c][i]);
            }
        });
        return new PtmFile(w, h, scales, biases, coeff, rgb);
    }

    /** The byte whose truncated decoding comes nearest to {@code value}. */
    static int quantise(double value, double scale, int bias) {
        int guess = (int) Math.round(value / scale) + bias, best = 0;
        double bestError = Double.MAX_VALUE;
        for (int b = guess - 1; b <= guess + 1; b++) {
            int c = Math.max(0, Math.min(255, b));
            double error = Math.abs(decode(c, scale, bias) - value);
            if (error < bestError) { bestError = error; best = c; }
        }
        return best;
    }

    static int decode(int b, double scale, int bias) { return (int) ((b - bias) * scale); }

    /** The header: every line ends in LF alone, as RTIViewer's reader expects. */
    String header() {
        StringBuilder s = new StringBuilder("PTM_1.2\nPTM_FORMAT_LRGB\n").append(width).append('\n').append(height).append('\n');
        for (int k = 0; k < 6; k++) s.append(k == 0 ? "" : " ").append(String.format(Locale.ROOT, "%.6f", scales[k]));
        s.append('\n');
        for (int k = 0; k < 6; k++) s.append(k == 0 ? "" : " ").append(biases[k]);
        return s.append('\n').toString();
    }

    /** Writes the file atomically, refusing to replace any of {@code inputs}. */
    public void write(Path target, Path... inputs) {
        AtomicFiles.write(target, temp -> {
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(temp), 1 << 16)) {
                out.write(header().getBytes(StandardCharsets.US_ASCII));
                out.write(coefficients);
                out.write(rgb);
            }
        }, inputs);
    }

    /** What RTIViewer shows under the directional light {@code l}: the decoding rules of the class comment. */
    public RgbaImage relight(Light l) {
        double lu = l.x(), lv = l.y();
        double[] basis = {lu * lu, lv * lv, lu * lv, lu, lv, 1};
        int[] out = new int[width * height];
        IntStream.range(0, height).parallel().forEach(y -> {
            int fileRow = height - 1 - y;
            for (int x = 0; x < width; x++) {
                int o = fileRow * width + x;
                double lum = 0;
                for (int k = 0; k < 6; k++) lum += decode(coefficients[6 * o + k] & 0xff, scales[k], biases[k]) * basis[k];
                double r = (rgb[3 * o] & 0xff) * lum / 255, g = (rgb[3 * o + 1] & 0xff) * lum / 255, b = (rgb[3 * o + 2] & 0xff) * lum / 255;
                out[y * width + x] = Psnr.pack(r / 255, g / 255, b / 255);
            }
        });
        return new RgbaImage(width, height, out);
    }

    /** Bytes on disk: header plus nine bytes a pixel. */
    long size() { return header().length() + 9L * width * height; }

}
