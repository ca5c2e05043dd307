package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.awt.image.IndexColorModel;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;

/** The PNG header read without ImageIO ({@link ImageFiles#size}) against ImageIO's PNG reader, on good and damaged headers. */
class PngHeaderTest {
    /** ImageIO's width and height of the PNG in {@code bytes}, or null where it refuses the header. */
    private static int[] imageIoSize(byte[] bytes) {
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(bytes))) {
            Iterator<ImageReader> readers = ImageIO.getImageReadersByFormatName("png");
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                return new int[] {reader.getWidth(0), reader.getHeight(0)};
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException refused) {
            return null;
        }
    }

    private static byte[] png(BufferedImage image) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertThat(ImageIO.write(image, "png", out)).isTrue();
        return out.toByteArray();
    }

    /** Every layout ImageIO writes: gray at 1, 2, 4, 8 and 16 bits, a palette, RGB, RGBA, and odd sizes. */
    private static List<byte[]> layouts() throws IOException {
        List<byte[]> out = new ArrayList<>();
        int[] types = {BufferedImage.TYPE_BYTE_BINARY, BufferedImage.TYPE_BYTE_GRAY, BufferedImage.TYPE_USHORT_GRAY,
                BufferedImage.TYPE_3BYTE_BGR, BufferedImage.TYPE_INT_ARGB, BufferedImage.TYPE_BYTE_INDEXED};
        for (int type : types) out.add(png(new BufferedImage(37, 5, type)));
        for (int bits : new int[] {2, 4}) {
            IndexColorModel grays = new IndexColorModel(bits, 1 << bits, new byte[1 << bits], new byte[1 << bits], new byte[1 << bits]);
            out.add(png(new BufferedImage(3, 70, BufferedImage.TYPE_BYTE_BINARY, grays)));
        }
        out.add(png(new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB)));
        return out;
    }

    @Test
    void every_layout_and_every_bundled_png_has_imageio_s_size_or_is_left_to_it() throws IOException {
        List<byte[]> files = layouts();
        try (Stream<Path> all = Stream.concat(Files.walk(Path.of("samples")), Files.walk(Path.of("src/test/resources")))) {
            for (Path p : (Iterable<Path>) all.filter(p -> p.toString().endsWith(".png"))::iterator) files.add(Files.readAllBytes(p));
        }
        int read = 0;
        for (byte[] f : files) {
            int[] ours = PngDecoder.headerSize(java.util.Arrays.copyOf(f, PngDecoder.HEADER_BYTES)), imageIo = imageIoSize(f);
            // the hostile fixtures (a JPEG named .png, a bare signature, text, no bytes) are ImageIO's to refuse
            if (imageIo == null) {
                assertThat(ours).isNull();
            } else {
                assertThat(ours).isNotNull().containsExactly(imageIo);
                read++;
            }
        }
        assertThat(read).isGreaterThan(10);
    }

    /** Each header byte changed, many ways: where ImageIO refuses the header this reader must too, else agree with it. */
    @Test
    void a_damaged_header_is_left_to_imageio() throws IOException {
        Random random = new Random(16);
        int refused = 0, checked = 0;
        for (byte[] good : layouts()) {
            for (int at = 0; at < PngDecoder.HEADER_BYTES + 4; at++) {  // the IHDR CRC too
                for (int k = 0; k < 12; k++) {
                    byte[] bad = good.clone();
                    bad[at] = (byte) (k < 4 ? k : k < 8 ? 0xFF - (k - 4) : random.nextInt(256));
                    int[] imageIo = imageIoSize(bad);
                    int[] ours = PngDecoder.headerSize(java.util.Arrays.copyOf(bad, PngDecoder.HEADER_BYTES));
                    if (imageIo == null) {
                        assertThat(ours).as("byte %d = %d", at, bad[at]).isNull();
                        refused++;
                    } else if (ours != null) {
                        assertThat(ours).as("byte %d = %d", at, bad[at]).containsExactly(imageIo);
                    }
                    checked++;
                }
            }
        }
        assertThat(refused).isGreaterThan(checked / 4);
        // too short for a header: ImageIO reads it (and names the problem)
        assertThat(PngDecoder.headerSize(new byte[8])).isNull();
    }

    @Test
    void image_files_size_reads_a_png_and_still_names_a_broken_one() throws IOException {
        Path dir = Files.createTempDirectory("png-header");
        Path good = dir.resolve("good.png"), truncated = dir.resolve("cut.png");
        byte[] bytes = png(new BufferedImage(41, 9, BufferedImage.TYPE_INT_ARGB));
        Files.write(good, bytes);
        Files.write(truncated, java.util.Arrays.copyOf(bytes, 20));
        assertThat(ImageFiles.size(good)).containsExactly(41, 9);
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> ImageFiles.size(truncated))
                .isInstanceOf(org.treps.model.BadInputException.class).hasMessageStartingWith(truncated.toString());
    }
}
