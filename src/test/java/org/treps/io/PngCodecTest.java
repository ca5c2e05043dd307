package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Random;
import java.util.stream.Stream;
import java.util.zip.Adler32;
import java.util.zip.CRC32;
import java.util.zip.DeflaterOutputStream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.model.RgbaImage;

/**
 * The PNG decoder must give ImageIO's pixels for every file it takes, and refuse the rest; the encoder's
 * files must decode (in ImageIO, the real consumer here) to exactly the samples it was given.
 */
class PngCodecTest {
    @TempDir Path dir;

    /** What ImageFiles gave before the decoder: ImageIO, then the raster conversion. */
    private static RgbaImage viaImageIo(Path f) throws IOException {
        return ImageFiles.toRgba(ImageIO.read(f.toFile()));
    }

    private static RgbaImage viaDecoder(Path f) throws IOException {
        RgbaImage img = PngDecoder.decode(Files.readAllBytes(f));
        assertThat(img).as("decoder takes %s", f.getFileName()).isNotNull();
        return img;
    }

    private static BufferedImage photoLike(int type, int w, int h, long seed) {
        BufferedImage img = new BufferedImage(w, h, type);
        Random r = new Random(seed);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                // smooth ramps with noise, and fully random pixels: every ImageIO row filter gets chosen somewhere
                int v = x * 255 / w ^ (y % 7 == 0 ? r.nextInt() : 0);
                img.setRGB(x, y, (r.nextInt(4) == 0 ? r.nextInt() : (v & 0xFF) * 0x010101 | (x + y & 0xFF) << 24));
            }
        return img;
    }

    @Test void decodes_imageio_pngs_of_every_common_layout_to_the_same_pixels() throws Exception {
        int[] types = {BufferedImage.TYPE_4BYTE_ABGR, BufferedImage.TYPE_3BYTE_BGR, BufferedImage.TYPE_BYTE_GRAY, BufferedImage.TYPE_INT_ARGB};
        for (int type : types) {
            Path f = dir.resolve("t" + type + ".png");
            ImageIO.write(photoLike(type, 61, 47, type), "png", f.toFile());
            assertThat(viaDecoder(f).pixels()).as("type %d", type).isEqualTo(viaImageIo(f).pixels());
        }
    }

    @Test void decodes_the_bundled_samples_as_imageio_does() throws Exception {
        try (Stream<Path> files = Files.walk(Path.of("samples"))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".png")).toList())
                assertThat(viaDecoder(f).pixels()).as("%s", f).isEqualTo(viaImageIo(f).pixels());
        }
    }

    @Test void undoes_all_five_row_filters_in_gray_gray_alpha_rgb_and_rgba() throws Exception {
        Random r = new Random(5);
        for (int colourType : new int[] {0, 4, 2, 6}) {
            int channels = switch (colourType) { case 0 -> 1; case 4 -> 2; case 2 -> 3; default -> 4; };
            int w = 23, h = 15;
            byte[] samples = new byte[w * h * channels];
            r.nextBytes(samples);
            Path f = dir.resolve("filters" + colourType + ".png");
            Files.write(f, pngWithEveryFilter(w, h, colourType, channels, 8, samples));
            assertThat(viaDecoder(f).pixels()).as("colour type %d", colourType).isEqualTo(viaImageIo(f).pixels());
        }
    }

    /** A 16-bit gray PNG (a height map) decodes to ImageIO's samples, and its 8-bit colour to ImageIO's colour, every row filter used. */
    @Test void decodes_16_bit_gray_to_imageio_samples_and_colour() throws Exception {
        Random r = new Random(12);
        int w = 29, h = 17;
        byte[] samples = new byte[w * h * 2];
        for (int i = 0; i < samples.length; i += 2) {
            int v = i % 6 == 0 ? r.nextInt(65536) : (i * 97) & 0xFFFF;   // noise and ramps, so every filter matters
            samples[i] = (byte) (v >>> 8);
            samples[i + 1] = (byte) v;
        }
        Path f = dir.resolve("gray16.png");
        Files.write(f, pngWithEveryFilter(w, h, 0, 2, 16, samples));
        BufferedImage viaImageIo = ImageIO.read(f.toFile());
        org.treps.model.DeepImage want = ImageFiles.deep(viaImageIo), got = PngDecoder.decodeGray16(Files.readAllBytes(f));
        assertThat(got).isNotNull();
        for (int i = 0; i < w * h; i++) assertThat(got.sample(i, 0)).as("sample %d", i).isEqualTo(want.sample(i, 0));
        assertThat(ImageFiles.toRgba(got).pixels()).isEqualTo(ImageFiles.toRgba(viaImageIo).pixels());
        org.treps.model.Painting p = PaintingFiles.open(f);
        assertThat(p.deepColour()).isNotNull();
        assertThat(p.colour().pixels()).isEqualTo(ImageFiles.toRgba(viaImageIo).pixels());
        // other 16-bit layouts stay with ImageIO
        Path rgb16 = dir.resolve("rgb16.png");
        Files.write(rgb16, pngWithEveryFilter(3, 2, 2, 6, 16, new byte[3 * 2 * 6]));
        assertThat(PngDecoder.decodeGray16(Files.readAllBytes(rgb16))).isNull();
        assertThat(PngDecoder.decodeGray16(java.util.Arrays.copyOf(Files.readAllBytes(f), 60))).as("truncated").isNull();
    }

    @Test void leaves_palettes_16_bit_and_damaged_files_to_imageio() throws Exception {
        Path indexed = dir.resolve("indexed.png");
        ImageIO.write(photoLike(BufferedImage.TYPE_BYTE_INDEXED, 9, 9, 1), "png", indexed.toFile());
        Path deep = dir.resolve("deep.png");
        ImageIO.write(new BufferedImage(9, 9, BufferedImage.TYPE_USHORT_GRAY), "png", deep.toFile());
        Path rgb = dir.resolve("rgb.png");
        ImageIO.write(photoLike(BufferedImage.TYPE_3BYTE_BGR, 90, 90, 2), "png", rgb.toFile());
        byte[] whole = Files.readAllBytes(rgb);
        assertThat(PngDecoder.decode(Files.readAllBytes(indexed))).isNull();
        assertThat(PngDecoder.decode(Files.readAllBytes(deep))).isNull();
        assertThat(PngDecoder.decode(java.util.Arrays.copyOf(whole, whole.length / 2))).as("truncated").isNull();
        assertThat(PngDecoder.decode("GIF89a not a png".getBytes())).isNull();
        // ImageFiles still reads the ones the decoder leaves, through ImageIO
        assertThat(ImageFiles.read(indexed).pixels()).isEqualTo(viaImageIo(indexed).pixels());
    }

    @Test void encoded_files_decode_to_the_samples_given_in_one_band_and_in_many() throws Exception {
        Random r = new Random(9);
        int[][] shapes = {{1, 1}, {37, 5}, {1000, 400}};  // the last is two 1 MB bands in RGB and RGBA
        for (int[] s : shapes) {
            for (int[] layout : new int[][] {{1, 1}, {1, 2}, {3, 1}, {4, 1}}) {
                byte[] samples = new byte[s[0] * s[1] * layout[0] * layout[1]];
                for (int i = 0; i < samples.length; i++) samples[i] = (byte) (i % 3 == 0 ? r.nextInt() : i / 7);
                Path f = dir.resolve("enc.png");
                try (var out = Files.newOutputStream(f)) {
                    PngEncoder.write(new PngEncoder.Pixels(s[0], s[1], layout[0], layout[1], samples), Map.of("Comment", "test"), out);
                }
                BufferedImage back = ImageIO.read(f.toFile());
                assertThat(back.getWidth()).isEqualTo(s[0]);
                int[] got = back.getRaster().getPixels(0, 0, s[0], s[1], (int[]) null);
                int[] want = new int[s[0] * s[1] * layout[0]];
                for (int i = 0; i < want.length; i++)
                    want[i] = layout[1] == 2 ? (samples[2 * i] & 0xFF) << 8 | (samples[2 * i + 1] & 0xFF) : samples[i] & 0xFF;
                assertThat(got).as("%dx%d, %d channels of %d bytes", s[0], s[1], layout[0], layout[1]).isEqualTo(want);
                if (layout[1] == 1) assertThat(viaDecoder(f).pixels()).isEqualTo(viaImageIo(f).pixels());
            }
        }
    }

    @Test void noisy_bands_are_huffman_coded_and_flat_ones_keep_their_matches() throws Exception {
        // 2048x1024 gray: two 1 MB bands, the first noise (Huffman only), the second flat (LZ77 matches)
        int w = 2048, h = 1024;
        byte[] samples = new byte[w * h];
        Random r = new Random(16);
        for (int i = 0; i < w * h / 2; i++) samples[i] = (byte) r.nextInt();
        Path f = dir.resolve("mixed.png");
        try (var out = Files.newOutputStream(f)) {
            PngEncoder.write(new PngEncoder.Pixels(w, h, 1, 1, samples), Map.of(), out);
        }
        BufferedImage back = ImageIO.read(f.toFile());
        byte[] got = new byte[w * h];
        back.getRaster().getDataElements(0, 0, w, h, got);
        assertThat(got).isEqualTo(samples);
        assertThat(viaDecoder(f).pixels()).isEqualTo(viaImageIo(f).pixels());
        // the noise cannot shrink; the flat half, Huffman-coded, would take at least 1 bit a pixel (128 KB)
        assertThat(Files.size(f)).isBetween((long) w * h / 2, (long) w * h / 2 + 40_000);
    }

    /**
     * Runs of Paeth rows (what PIL and libpng write for photos) are unfiltered two rows at once: odd and even runs,
     * starting on the first row and after it, at widths of 1 and 2 pixels too, give ImageIO's pixels.
     */
    @Test void runs_of_paeth_rows_decode_as_imageio_decodes_them() throws Exception {
        Random r = new Random(17);
        int[] pattern = {4, 4, 4, 0, 4, 4, 1, 4, 2, 4, 4, 4, 4, 3, 4};
        for (int w : new int[] {1, 2, 5, 64}) {
            int h = 23;
            byte[] samples = new byte[w * h * 3];
            r.nextBytes(samples);
            Path f = dir.resolve("paeth" + w + ".png");
            Files.write(f, pngWithFilters(w, h, 2, 3, 8, samples, y -> pattern[y % pattern.length]));
            assertThat(viaDecoder(f).pixels()).as("width %d", w).isEqualTo(viaImageIo(f).pixels());
            byte[] rows = PngDecoder.decodeRgb8(Files.readAllBytes(f)).rows();
            for (int y = 0; y < h; y++)
                for (int i = 0; i < 3 * w; i++)
                    if (rows[y * (1 + 3 * w) + 1 + i] != samples[y * 3 * w + i]) assertThat(rows[y * (1 + 3 * w) + 1 + i]).as("width %d row %d byte %d", w, y, i).isEqualTo(samples[y * 3 * w + i]);
        }
    }

    /** The branch-free predictor against the PNG specification's own wording, for every byte triple. */
    @Test void paeth_is_the_specifications_predictor_for_every_triple() {
        for (int a = 0; a < 256; a++)
            for (int b = 0; b < 256; b++)
                for (int c = 0; c < 256; c++) {
                    int p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
                    int spec = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
                    if (PngDecoder.paeth(a, b, c) != spec) assertThat(PngDecoder.paeth(a, b, c)).as("paeth(%d, %d, %d)", a, b, c).isEqualTo(spec);
                }
    }

    @Test void adler_of_joined_bands_is_the_adler_of_the_whole() {
        byte[] all = new byte[200_003];
        new Random(3).nextBytes(all);
        for (int cut : new int[] {0, 1, 65521, 100_000, all.length}) {
            Adler32 a = new Adler32(), b = new Adler32(), whole = new Adler32();
            a.update(all, 0, cut);
            b.update(all, cut, all.length - cut);
            whole.update(all);
            assertThat(PngEncoder.combineAdler(a.getValue(), b.getValue(), all.length - cut)).as("cut at %d", cut).isEqualTo(whole.getValue());
        }
    }

    /** A PNG whose row y uses filter y mod 5, written by hand (no encoder here picks its own filters); {@code bpp} bytes a pixel. */
    private static byte[] pngWithEveryFilter(int w, int h, int colourType, int bpp, int depth, byte[] s) throws IOException {
        return pngWithFilters(w, h, colourType, bpp, depth, s, y -> y % 5);
    }

    /** The same with row y filtered by {@code filterOf(y)}. */
    private static byte[] pngWithFilters(int w, int h, int colourType, int bpp, int depth, byte[] s, java.util.function.IntUnaryOperator filterOf) throws IOException {
        ByteArrayOutputStream raw = new ByteArrayOutputStream();
        int stride = w * bpp;
        for (int y = 0; y < h; y++) {
            int f = filterOf.applyAsInt(y);
            raw.write(f);
            for (int i = 0; i < stride; i++) {
                int x = s[y * stride + i] & 0xFF;
                int a = i >= bpp ? s[y * stride + i - bpp] & 0xFF : 0;
                int b = y > 0 ? s[(y - 1) * stride + i] & 0xFF : 0;
                int c = i >= bpp && y > 0 ? s[(y - 1) * stride + i - bpp] & 0xFF : 0;
                int pred = switch (f) { case 0 -> 0; case 1 -> a; case 2 -> b; case 3 -> (a + b) / 2; default -> PngDecoder.paeth(a, b, c); };
                raw.write(x - pred);
            }
        }
        ByteArrayOutputStream z = new ByteArrayOutputStream();
        try (DeflaterOutputStream d = new DeflaterOutputStream(z)) { d.write(raw.toByteArray()); }
        ByteArrayOutputStream png = new ByteArrayOutputStream();
        png.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        byte[] ihdr = {0, 0, 0, (byte) w, 0, 0, 0, (byte) h, (byte) depth, (byte) colourType, 0, 0, 0};
        chunk(png, "IHDR", ihdr);
        chunk(png, "IDAT", z.toByteArray());
        chunk(png, "IEND", new byte[0]);
        return png.toByteArray();
    }

    private static void chunk(ByteArrayOutputStream out, String type, byte[] data) throws IOException {
        out.write(new byte[] {(byte) (data.length >>> 24), (byte) (data.length >>> 16), (byte) (data.length >>> 8), (byte) data.length});
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
        out.write(t);
        out.write(data);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data);
        long c = crc.getValue();
        out.write(new byte[] {(byte) (c >>> 24), (byte) (c >>> 16), (byte) (c >>> 8), (byte) c});
    }
}
