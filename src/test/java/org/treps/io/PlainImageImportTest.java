package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.image.BufferedImage;
import java.awt.image.IndexColorModel;
import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import java.util.zip.CRC32;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.BadInputException;
import org.treps.model.Painting;
import org.treps.model.RgbaImage;

/** Plain images open as paintings with no strokes; broken ones are refused with one clear line. */
class PlainImageImportTest {
    @TempDir Path dir;

    @Test void rgbaPngReadsExactly() {
        RgbaImage img = SamplePaintings.noise(new Random(1), 17, 9);
        Path file = dir.resolve("photo.png");
        ImageFiles.writePng(img, file);

        Painting p = PaintingFiles.open(file);

        assertThat(p.name()).isEqualTo("photo");
        assertThat(p.source()).isEqualTo(file);
        assertThat(p.hasStrokes()).isFalse();
        assertThat(p.stats().atlasPages()).isZero();
        assertThat(p.colour()).isEqualTo(img);
    }

    @Test void jpegReadsCloseToWhatWasWritten() throws IOException {
        BufferedImage src = new BufferedImage(64, 48, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 48; y++) for (int x = 0; x < 64; x++) src.setRGB(x, y, (x * 4) << 16 | (y * 5) << 8 | 128);
        Path file = dir.resolve("photo.jpg");
        assertThat(ImageIO.write(src, "jpeg", file.toFile())).isTrue();

        RgbaImage got = PaintingFiles.open(file).colour();

        // a smooth gradient at the default quality (0.75) comes back within a few levels on average
        assertThat(meanChannelDifference(got, src)).isLessThan(3.0);
        assertThat(got.argb(10, 10) >>> 24).isEqualTo(255);
    }

    @Test void bmpReadsExactly() throws IOException {
        BufferedImage src = randomRgb(23, 11, BufferedImage.TYPE_3BYTE_BGR);
        Path file = dir.resolve("scan.bmp");
        assertThat(ImageIO.write(src, "bmp", file.toFile())).isTrue();
        assertSamePixels(PaintingFiles.open(file).colour(), src);
    }

    @Test void gifReadsExactlyIncludingTransparency() throws IOException {
        byte[] r = {0, (byte) 255, 0, 0}, g = {0, 0, (byte) 255, 0}, b = {0, 0, 0, (byte) 255};
        IndexColorModel palette = new IndexColorModel(2, 4, r, g, b, 0);
        BufferedImage src = new BufferedImage(12, 7, BufferedImage.TYPE_BYTE_INDEXED, palette);
        Random rnd = new Random(5);
        for (int y = 0; y < 7; y++) for (int x = 0; x < 12; x++) src.getRaster().setSample(x, y, 0, rnd.nextInt(4));
        Path file = dir.resolve("icon.gif");
        assertThat(ImageIO.write(src, "gif", file.toFile())).isTrue();

        RgbaImage got = PaintingFiles.open(file).colour();

        for (int y = 0; y < 7; y++)
            for (int x = 0; x < 12; x++) {
                int want = src.getRGB(x, y);
                if (want >>> 24 == 0) assertThat(got.argb(x, y) >>> 24).isZero();
                else assertThat(got.argb(x, y)).isEqualTo(want);
            }
    }

    @Test void sixteenBitGrayPngScalesToEightBitsWithoutGammaShift() throws IOException {
        BufferedImage src = new BufferedImage(4, 1, BufferedImage.TYPE_USHORT_GRAY);
        int[] values = {0, 16384, 32768, 65535};
        for (int x = 0; x < 4; x++) src.getRaster().setSample(x, 0, 0, values[x]);
        Path file = dir.resolve("height.png");
        assertThat(ImageIO.write(src, "png", file.toFile())).isTrue();

        Painting p = PaintingFiles.open(file);

        int[] expected = {0, 64, 128, 255}; // round(v * 255 / 65535)
        for (int x = 0; x < 4; x++) assertThat(p.colour().argb(x, 0)).isEqualTo(0xFF000000 | expected[x] * 0x010101);
        // the 16-bit samples stay available to the height-map import
        BufferedImage raw = ImageFiles.readBuffered(file);
        assertThat(raw.getColorModel().getComponentSize(0)).isEqualTo(16);
        for (int x = 0; x < 4; x++) assertThat(raw.getRaster().getSample(x, 0, 0)).isEqualTo(values[x]);
    }

    @Test void eightBitGrayKeepsItsLevels() throws IOException {
        BufferedImage src = new BufferedImage(3, 1, BufferedImage.TYPE_BYTE_GRAY);
        src.getRaster().setSamples(0, 0, 3, 1, 0, new int[] {0, 128, 250});
        Path file = dir.resolve("gray.png");
        assertThat(ImageIO.write(src, "png", file.toFile())).isTrue();
        RgbaImage got = PaintingFiles.open(file).colour();
        assertThat(got.pixels()).containsExactly(0xFF000000, 0xFF808080, 0xFFFAFAFA);
    }

    @Test void aJpegNamedPngIsReadByItsContent() throws IOException {
        BufferedImage src = new BufferedImage(16, 16, BufferedImage.TYPE_INT_RGB);
        for (int i = 0; i < 256; i++) src.setRGB(i % 16, i / 16, 0x406080);
        Path file = dir.resolve("really-a-jpeg.png");
        assertThat(ImageIO.write(src, "jpeg", file.toFile())).isTrue();
        assertThat(meanChannelDifference(PaintingFiles.open(file).colour(), src)).isLessThan(2.0);
    }

    @Test void aTruncatedPngIsRefused() throws IOException {
        Path whole = dir.resolve("whole.png");
        ImageFiles.writePng(SamplePaintings.noise(new Random(2), 64, 64), whole);
        byte[] bytes = Files.readAllBytes(whole);
        Path cut = Files.write(dir.resolve("cut.png"), Arrays.copyOf(bytes, bytes.length / 2));
        assertThatThrownBy(() -> PaintingFiles.open(cut)).isInstanceOfSatisfying(BadInputException.class, e -> {
            assertThat(e.file()).isEqualTo(cut);
            assertThat(e.getMessage()).startsWith(cut + ": not a readable image, or truncated").doesNotContain("\n");
        });
    }

    @Test void aZeroByteFileIsRefused() throws IOException {
        Path empty = Files.createFile(dir.resolve("empty.png"));
        assertThatThrownBy(() -> PaintingFiles.open(empty)).isInstanceOf(BadInputException.class)
                .hasMessage(empty + ": the file is empty (0 bytes)");
    }

    @Test void textThatIsNoImageIsRefused() throws IOException {
        Path text = Files.writeString(dir.resolve("notes.png"), "just some words, not pixels");
        assertThatThrownBy(() -> PaintingFiles.open(text)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("not an image in a format TRePS reads");
    }

    @Test void aMissingFileIsRefused() {
        Path missing = dir.resolve("nope.png");
        assertThatThrownBy(() -> PaintingFiles.open(missing)).isInstanceOf(BadInputException.class)
                .hasMessage(missing + ": file not found");
    }

    /** Security regression: a 100000x100000 header (40 GB of pixels) is refused from the header alone. */
    @Test void aHugeDeclaredSizeIsRefusedBeforeDecoding() throws IOException {
        Path huge = Files.write(dir.resolve("huge.png"), pngHeaderOnly(100_000, 100_000));
        long before = usedHeap();
        assertThatThrownBy(() -> PaintingFiles.open(huge)).isInstanceOf(BadInputException.class)
                .hasMessage(huge + ": image header declares size 100000x100000 exceeds the largest side TRePS handles (32768)");
        assertThat(usedHeap() - before).isLessThan(64L << 20);
    }

    /** The PNG signature, an IHDR for an 8-bit RGBA image of the given size, a tiny IDAT and IEND. */
    static byte[] pngHeaderOnly(int width, int height) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        ByteArrayOutputStream ihdr = new ByteArrayOutputStream();
        DataOutputStream h = new DataOutputStream(ihdr);
        h.writeInt(width);
        h.writeInt(height);
        h.write(new byte[] {8, 6, 0, 0, 0});
        chunk(out, "IHDR", ihdr.toByteArray());
        chunk(out, "IDAT", new byte[] {0x78, (byte) 0x9C, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
        chunk(out, "IEND", new byte[0]);
        return bytes.toByteArray();
    }

    private static void chunk(DataOutputStream out, String type, byte[] data) throws IOException {
        out.writeInt(data.length);
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        out.write(t);
        out.write(data);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data);
        out.writeInt((int) crc.getValue());
    }

    private static long usedHeap() {
        Runtime rt = Runtime.getRuntime();
        return rt.totalMemory() - rt.freeMemory();
    }

    private static BufferedImage randomRgb(int w, int h, int type) {
        BufferedImage img = new BufferedImage(w, h, type);
        Random rnd = new Random(w * 31L + h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) img.setRGB(x, y, rnd.nextInt());
        return img;
    }

    private static void assertSamePixels(RgbaImage got, BufferedImage want) {
        assertThat(got.width()).isEqualTo(want.getWidth());
        assertThat(got.height()).isEqualTo(want.getHeight());
        for (int y = 0; y < got.height(); y++)
            for (int x = 0; x < got.width(); x++) assertThat(got.argb(x, y)).isEqualTo(want.getRGB(x, y) | 0xFF000000);
    }

    private static double meanChannelDifference(RgbaImage got, BufferedImage want) {
        assertThat(got.width()).isEqualTo(want.getWidth());
        assertThat(got.height()).isEqualTo(want.getHeight());
        long sum = 0;
        for (int y = 0; y < got.height(); y++)
            for (int x = 0; x < got.width(); x++) {
                int a = got.argb(x, y), b = want.getRGB(x, y);
                for (int shift = 0; shift < 24; shift += 8) sum += Math.abs((a >> shift & 0xFF) - (b >> shift & 0xFF));
            }
        return sum / (3.0 * got.width() * got.height());
    }
}
