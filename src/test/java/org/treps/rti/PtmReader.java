package org.treps.rti;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.treps.model.RgbaImage;

/**
 * A PTM 1.2 LRGB reader written from the format's description in issue 13 and docs/rti.md, not from
 * {@link PtmFile}: header lines ending in LF alone, w·h·6 coefficient bytes then w·h·3 RGB bytes, both
 * bottom scanline first; coefficient = (byte − bias)·scale truncated to an integer, as RTIViewer does, and
 * the pixel shown is RGB·L/255 with L = a0·lu² + a1·lv² + a2·lu·lv + a3·lu + a4·lv + a5.
 */
final class PtmReader {
    final int width, height;
    final double[] scales = new double[6];
    final int[] biases = new int[6];
    /** a0..a5 of pixel i at 6i.., top row first (flipped from the file's order) */
    final int[] coefficients;
    /** R,G,B of pixel i at 3i.., top row first */
    final int[] rgb;
    /** true when a header line ended in CR LF */
    boolean sawCarriageReturn;

    PtmReader(Path file) throws IOException {
        byte[] data = Files.readAllBytes(file);
        int[] at = {0};
        expect(line(data, at), "PTM_1.2");
        expect(line(data, at), "PTM_FORMAT_LRGB");
        width = Integer.parseInt(line(data, at));
        height = Integer.parseInt(line(data, at));
        String[] s = line(data, at).split(" ", -1);
        if (s.length != 6) throw new IOException("need 6 scales separated by single spaces, got '" + String.join(" ", s) + "'");
        for (int k = 0; k < 6; k++) scales[k] = Double.parseDouble(s[k]);
        String[] b = line(data, at).split(" ", -1);
        if (b.length != 6) throw new IOException("need 6 biases, got " + b.length);
        for (int k = 0; k < 6; k++) {
            biases[k] = Integer.parseInt(b[k]);
            if (biases[k] < 0 || biases[k] > 255) throw new IOException("bias " + biases[k] + " outside 0..255");
        }
        int n = width * height;
        if (data.length - at[0] != 9L * n) throw new IOException("payload is " + (data.length - at[0]) + " bytes, expected " + 9L * n);
        coefficients = new int[6 * n];
        rgb = new int[3 * n];
        int p = at[0];
        for (int fileRow = 0; fileRow < height; fileRow++)
            for (int x = 0; x < width; x++) {
                int i = (height - 1 - fileRow) * width + x;
                for (int k = 0; k < 6; k++) coefficients[6 * i + k] = (int) (((data[p++] & 0xff) - biases[k]) * scales[k]);
            }
        for (int fileRow = 0; fileRow < height; fileRow++)
            for (int x = 0; x < width; x++) {
                int i = (height - 1 - fileRow) * width + x;
                for (int c = 0; c < 3; c++) rgb[3 * i + c] = data[p++] & 0xff;
            }
    }

    /** The image RTIViewer shows for the light (lu, lv). */
    RgbaImage relight(double lu, double lv) {
        int[] out = new int[width * height];
        for (int i = 0; i < out.length; i++) {
            int a = 6 * i;
            double l = coefficients[a] * lu * lu + coefficients[a + 1] * lv * lv + coefficients[a + 2] * lu * lv
                    + coefficients[a + 3] * lu + coefficients[a + 4] * lv + coefficients[a + 5];
            int px = 0xff000000;
            for (int c = 0; c < 3; c++) px |= clamp(rgb[3 * i + c] * l / 255) << (16 - 8 * c);
            out[i] = px;
        }
        return new RgbaImage(width, height, out);
    }

    private static int clamp(double v) { return (int) Math.round(Math.max(0, Math.min(255, v))); }

    private String line(byte[] data, int[] at) throws IOException {
        ByteArrayOutputStream s = new ByteArrayOutputStream();
        while (at[0] < data.length && data[at[0]] != '\n') s.write(data[at[0]++]);
        if (at[0] >= data.length) throw new IOException("header line without LF");
        at[0]++;
        String text = s.toString(StandardCharsets.US_ASCII);
        if (text.endsWith("\r")) sawCarriageReturn = true;
        return text;
    }

    private static void expect(String got, String want) throws IOException {
        if (!got.equals(want)) throw new IOException("expected '" + want + "', got '" + got + "'");
    }
}
