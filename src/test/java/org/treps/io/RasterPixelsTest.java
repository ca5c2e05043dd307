package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The fast ARGB path must give exactly what BufferedImage.getRGB gives, for every layout it accepts. */
class RasterPixelsTest {
    @TempDir Path dir;

    private static BufferedImage random(int type, long seed) {
        BufferedImage img = new BufferedImage(37, 23, type);
        Random r = new Random(seed);
        for (int y = 0; y < img.getHeight(); y++)
            for (int x = 0; x < img.getWidth(); x++) img.setRGB(x, y, r.nextInt());
        return img;
    }

    private static int[] viaGetRgb(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }

    private static int[] fast(BufferedImage img) {
        int[] argb = new int[img.getWidth() * img.getHeight()];
        assertThat(RasterPixels.toArgb(img, argb)).as("layout handled").isTrue();
        return argb;
    }

    @ParameterizedTest
    @ValueSource(ints = {BufferedImage.TYPE_4BYTE_ABGR, BufferedImage.TYPE_3BYTE_BGR, BufferedImage.TYPE_INT_ARGB, BufferedImage.TYPE_INT_RGB})
    void colour_layouts_match_getRGB(int type) {
        BufferedImage img = random(type, type);
        assertThat(fast(img)).isEqualTo(viaGetRgb(img));
    }

    @Test void decoded_pngs_match_getRGB_and_gray_keeps_its_samples() throws Exception {
        for (int type : new int[] {BufferedImage.TYPE_4BYTE_ABGR, BufferedImage.TYPE_3BYTE_BGR, BufferedImage.TYPE_INT_ARGB}) {
            Path f = dir.resolve("t" + type + ".png");
            ImageIO.write(random(type, 7), "png", f.toFile());
            BufferedImage decoded = ImageIO.read(f.toFile());
            assertThat(fast(decoded)).as("type %d through PNG", type).isEqualTo(viaGetRgb(decoded));
        }
        BufferedImage gray = new BufferedImage(5, 1, BufferedImage.TYPE_BYTE_GRAY);
        gray.getRaster().setSamples(0, 0, 5, 1, 0, new int[] {0, 1, 128, 200, 255});
        Path f = dir.resolve("gray.png");
        ImageIO.write(gray, "png", f.toFile());
        // getRGB would brighten gray 128 to 188 (linear gray); TRePS takes the sample as it is
        assertThat(fast(ImageIO.read(f.toFile()))).containsExactly(0xFF000000, 0xFF010101, 0xFF808080, 0xFFC8C8C8, 0xFFFFFFFF);
    }

    @Test void refuses_layouts_it_does_not_know() {
        int[] argb = new int[37 * 23];
        assertThat(RasterPixels.toArgb(random(BufferedImage.TYPE_4BYTE_ABGR_PRE, 1), argb)).isFalse();
        assertThat(RasterPixels.toArgb(random(BufferedImage.TYPE_USHORT_GRAY, 1), argb)).isFalse();
        assertThat(RasterPixels.toArgb(random(BufferedImage.TYPE_BYTE_INDEXED, 1), argb)).isFalse();
        assertThat(RasterPixels.toArgb(random(BufferedImage.TYPE_INT_BGR, 1), argb)).isFalse();
        BufferedImage whole = random(BufferedImage.TYPE_4BYTE_ABGR, 2);
        assertThat(RasterPixels.toArgb(whole.getSubimage(3, 4, 10, 10), new int[100])).as("a sub-image shares a larger raster").isFalse();
    }
}
