package org.treps.rti;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Details of the two formats that a viewer would trip over. */
class RtiFormatsTest {
    @TempDir Path dir;

    @Test void jpegPlanesAreNotChromaSubsampledThoughImageIoWouldBe() throws IOException {
        BufferedImage noise = new BufferedImage(48, 32, BufferedImage.TYPE_INT_RGB);
        Random rnd = new Random(13);
        for (int y = 0; y < 32; y++) for (int x = 0; x < 48; x++) noise.setRGB(x, y, rnd.nextInt(1 << 24));
        Path ours = dir.resolve("ours.jpg"), plain = dir.resolve("plain.jpg");
        JpegPlanes.write(noise, ours, 97);
        ImageIO.write(noise, "jpg", plain.toFile());
        assertThat(JpegSampling.factors(ours)).containsExactly(0x11, 0x11, 0x11);
        // what the check guards against: ImageIO's default subsamples luma 2x2 relative to chroma (4:2:0)
        assertThat(JpegSampling.factors(plain).get(0)).isEqualTo(0x22);
        // and the 4:4:4 file keeps the three channels' detail: every channel within a few levels
        BufferedImage back = ImageIO.read(ours.toFile());
        double worst = 0;
        for (int y = 0; y < 32; y++)
            for (int x = 0; x < 48; x++)
                for (int s = 0; s <= 16; s += 8)
                    worst = Math.max(worst, Math.abs((back.getRGB(x, y) >> s & 0xff) - (noise.getRGB(x, y) >> s & 0xff)));
        assertThat(worst).isLessThan(40);
    }

    @Test void ptmHeaderIsLfOnlyWithIntegerBiasesAndZeroInEveryRange() throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.random(20, 10, 4);
        RtiFit.Result fit = RtiFit.fit(RtiBasis.PTM, RtiFit.Colour.LRGB, LightDome.lights(16), new DiffuseImages(s.colour(), s.normals())::image);
        PtmFile ptm = PtmFile.of(fit);
        Path file = dir.resolve("x.ptm");
        ptm.write(file);
        byte[] bytes = Files.readAllBytes(file);
        String head = new String(bytes, 0, ptm.header().length(), StandardCharsets.US_ASCII);
        String[] lines = head.split("\n", -1);
        assertThat(lines[0]).isEqualTo("PTM_1.2");
        assertThat(lines[1]).isEqualTo("PTM_FORMAT_LRGB");
        assertThat(lines[2]).isEqualTo("20");
        assertThat(lines[3]).isEqualTo("10");
        assertThat(head).doesNotContain("\r");
        assertThat(lines[4].split(" ")).hasSize(6);
        assertThat(lines[5]).matches("\\d{1,3}( \\d{1,3}){5}");
        assertThat(bytes.length).isEqualTo(ptm.header().length() + 9 * 200);
        for (int k = 0; k < 6; k++) {
            // byte = bias decodes to exactly 0, and it is a byte value
            assertThat(ptm.biases()[k]).isBetween(0, 255);
            assertThat(PtmFile.decode(ptm.biases()[k], ptm.scales()[k], ptm.biases()[k])).isZero();
        }
    }

    @Test void ptmQuantisationIsTheNearestTruncatedValue() {
        for (double scale : new double[] {1, 1.37, 2.0})
            for (double v = -100; v <= 100; v += 0.37) {
                int b = PtmFile.quantise(v, scale, 128);
                assertThat(Math.abs(PtmFile.decode(b, scale, 128) - v)).as("v %s scale %s", v, scale).isLessThanOrEqualTo(scale);
            }
    }

    @Test void relightInfoJsonNamesEveryField() throws IOException {
        RtiSurfaces.Surface s = RtiSurfaces.random(12, 9, 5);
        var lights = LightDome.lights(10);
        RtiFit.Result fit = RtiFit.fit(RtiBasis.HSH, RtiFit.Colour.RGB, lights, new DiffuseImages(s.colour(), s.normals())::image);
        new RelightFolder(fit, lights).write(dir);
        var info = JsonTrees.object(JsonTrees.parse(Files.readString(dir.resolve("info.json"))));
        assertThat(info).containsKeys("width", "height", "format", "type", "colorspace", "nplanes", "quality", "lights", "materials");
        assertThat(JsonTrees.numbers(info.get("lights"))[0]).isEqualTo(lights.get(0).x(), org.assertj.core.api.Assertions.within(1e-6));
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString()).sorted().toList())
                    .containsExactly("info.json", "plane_0.jpg", "plane_1.jpg", "plane_2.jpg", "plane_3.jpg", "plane_4.jpg",
                            "plane_5.jpg", "plane_6.jpg", "plane_7.jpg", "plane_8.jpg");
        }
    }
}
