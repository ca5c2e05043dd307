package org.treps.io.capture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.awt.image.WritableRaster;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;

/** Photos in linear light: sRGB undone, 16 bits kept, PNG, TIFF and JPEG alike, held or streamed. */
class LinearPhotosTest {
    @TempDir Path dir;

    Path gray16(String name, int... samples) throws Exception {
        BufferedImage img = new BufferedImage(samples.length, 1, BufferedImage.TYPE_USHORT_GRAY);
        WritableRaster r = img.getRaster();
        for (int x = 0; x < samples.length; x++) r.setSample(x, 0, 0, samples[x]);
        Path f = dir.resolve(name);
        ImageIO.write(img, name.substring(name.lastIndexOf('.') + 1), f.toFile());
        return f;
    }

    Path rgb8(String name, int w, int h, int rgb) throws Exception {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) img.setRGB(x, y, rgb);
        Path f = dir.resolve(name);
        ImageIO.write(img, name.substring(name.lastIndexOf('.') + 1), f.toFile());
        return f;
    }

    static float[] row(LinearPhotos p, int k) {
        float[] rgb = new float[3 * p.width()];
        p.photo(k).row(0, rgb);
        return rgb;
    }

    @Test void sixteen_bit_png_and_tiff_keep_their_16_bits_through_the_srgb_curve() throws Exception {
        // two samples one 16-bit step apart, which 8 bits would merge
        Path png = gray16("a.png", 20000, 20001, 65535), tif = gray16("b.tif", 20000, 20001, 65535), third = gray16("c.png", 0, 0, 0);
        for (long cache : new long[] {0, Long.MAX_VALUE}) {
            LinearPhotos p = new LinearPhotos(List.of(png, tif, third), LinearPhotos.Encoding.SRGB, cache);
            for (int k = 0; k < 2; k++) {
                float[] v = row(p, k);
                assertEquals(LinearPhotos.srgbToLinear(20000 / 65535.0), v[0], 2e-5);
                assertNotEquals(v[0], v[3], "a 16-bit step survives");
                assertEquals(v[0], v[1]);
                assertEquals(1f, v[6], 1e-6f);
            }
            assertEquals(cache > 0, p.held());
        }
    }

    @Test void linear_photos_are_taken_as_they_are() throws Exception {
        Path a = gray16("a.png", 32768), b = gray16("b.png", 0), c = gray16("c.png", 65535);
        LinearPhotos p = new LinearPhotos(List.of(a, b, c), LinearPhotos.Encoding.LINEAR, 0);
        assertEquals(32768 / 65535.0, row(p, 0)[0], 2e-5);
    }

    @Test void eight_bit_png_and_jpeg_are_linearised() throws Exception {
        Path a = rgb8("a.png", 4, 2, 0x808080), b = rgb8("b.jpg", 4, 2, 0x808080), c = rgb8("c.png", 4, 2, 0x202020);
        LinearPhotos p = new LinearPhotos(List.of(a, b, c), LinearPhotos.Encoding.SRGB, Long.MAX_VALUE);
        double mid = LinearPhotos.srgbToLinear(128 / 255.0);
        assertEquals(mid, row(p, 0)[0], 2e-5);
        assertEquals(mid, row(p, 1)[0], 0.02, "JPEG, within its rounding");
        assertTrue(row(p, 2)[0] < 0.02);
    }

    @Test void a_photo_of_another_size_is_refused_before_decoding() throws Exception {
        Path a = rgb8("a.png", 4, 2, 0), b = rgb8("b.png", 4, 2, 0), c = rgb8("c.png", 5, 2, 0);
        BadInputException e = assertThrows(BadInputException.class, () -> new LinearPhotos(List.of(a, b, c), LinearPhotos.Encoding.SRGB, 0));
        assertTrue(e.getMessage().contains("c.png: photo is 5x2 but a.png is 4x2"), e.getMessage());
    }

    @Test void lp_files_round_trip_and_take_names_with_spaces() throws Exception {
        Path a = rgb8("photo one.png", 2, 2, 0), b = rgb8("b.png", 2, 2, 0);
        Path lp = dir.resolve("set.lp");
        LpFile.write(lp, List.of(new LpFile.Entry(a, 0.5, -0.25, 0.8), new LpFile.Entry(b, -1, 0, 0.1)));
        List<LpFile.Entry> back = LpFile.read(lp);
        assertEquals(2, back.size());
        assertEquals(a.toAbsolutePath().normalize(), back.get(0).photo());
        assertEquals(-0.25, back.get(0).y(), 1e-6);
        assertTrue(java.nio.file.Files.readAllLines(lp).get(1).startsWith("photo one.png "), "relative to the LP file");
    }
}
