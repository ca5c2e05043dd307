package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;

/** An 8-bit RGB PNG read a row at a time gives the rows the whole decode gives; other files are left to the whole readers. */
class PngRgbRowsTest {
    @TempDir Path dir;

    @Test void rowsAreThoseOfTheWholeDecodeForImageIOsFiltersAndOurs() throws Exception {
        int w = 301, h = 203;
        Random rnd = new Random(5);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_3BYTE_BGR);
        byte[] px = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        // smooth areas, edges and noise, so ImageIO's per-row choice takes every filter type
        for (int i = 0; i < px.length; i++) px[i] = (byte) (i / 3 % w < 100 ? i / 7 : i / 3 / w < 100 ? rnd.nextInt(256) : (i % 251) * (i / 3 / w % 3));
        Path imageio = dir.resolve("imageio.png"), ours = dir.resolve("ours.png");
        ImageFiles.writePng(img, imageio);
        byte[] rgb = new byte[3 * w * h];
        for (int i = 0; i < w * h; i++) { rgb[3 * i] = px[3 * i + 2]; rgb[3 * i + 1] = px[3 * i + 1]; rgb[3 * i + 2] = px[3 * i]; }
        ImageFiles.writePng(new PngEncoder.Pixels(w, h, 3, 1, rgb), Map.of("k", "v"), ours);
        for (Path f : new Path[] {imageio, ours}) {
            byte[] whole = ImageFiles.readRgb8Png(f, w, h);
            assertThat(whole).isNotNull();
            PngRgbRows rows = PngRgbRows.open(f);
            assertThat(rows).isNotNull();
            assertThat(rows.width()).isEqualTo(w);
            byte[] row = new byte[3 * w];
            for (int y = 0; y < h; y++) {
                rows.next(row, 0);
                int from = y * (1 + 3 * w) + 1;
                assertThat(row).as("%s row %d", f.getFileName(), y).isEqualTo(Arrays.copyOfRange(whole, from, from + 3 * w));
            }
            assertThat(Arrays.copyOfRange(row, 0, 3)).isEqualTo(Arrays.copyOfRange(rgb, 3 * w * (h - 1), 3 * w * (h - 1) + 3));
        }
    }

    @Test void otherLayoutsAreLeftToTheWholeReaders() throws Exception {
        Path rgba = dir.resolve("rgba.png");
        ImageFiles.writePng(new org.treps.model.RgbaImage(4, 3, new int[12]), rgba);
        assertThat(PngRgbRows.open(rgba)).isNull();
        Path text = Files.writeString(dir.resolve("not.png"), "not a png");
        assertThat(PngRgbRows.open(text)).isNull();
    }

    @Test void aTruncatedFileIsABadInputNamingIt() throws Exception {
        int w = 64, h = 64;
        byte[] rgb = new byte[3 * w * h];
        new Random(1).nextBytes(rgb);
        Path f = dir.resolve("cut.png");
        ImageFiles.writePng(new PngEncoder.Pixels(w, h, 3, 1, rgb), Map.of(), f);
        byte[] all = Files.readAllBytes(f);
        Files.write(f, Arrays.copyOf(all, all.length / 2));
        PngRgbRows rows = PngRgbRows.open(f);
        assertThat(rows).isNotNull();
        byte[] row = new byte[3 * w];
        assertThatThrownBy(() -> { for (int y = 0; y < h; y++) rows.next(row, 0); })
                .isInstanceOf(BadInputException.class).hasMessageContaining(f.toString()).hasMessageContaining("row");
    }
}
