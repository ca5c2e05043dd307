package org.treps.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.io.maps.NormalMapFiles;
import org.treps.model.NormalMap;
import org.treps.model.YAxis;

/**
 * 16 bits in, through and out: a 16-bit gray ramp from 0 to 0.1 opened as a plain-image painting keeps
 * thousands of levels to the exported 16-bit height map, and its normals come out smooth in a 16-bit
 * normal map (cut to 8 bits first, the same ramp has 26 levels and its normals alternate: terraces).
 */
class SixteenBitTest {
    private static final int W = 4096, H = 4;
    private static final double TOP = 0.1;
    @TempDir Path dir;

    @Test void a_16_bit_ramp_keeps_its_levels_and_smooth_normals() throws IOException {
        Path ramp = ramp(16);
        Path height = dir.resolve("h.png"), normal = dir.resolve("n.png");
        Cli r = Cli.run("build", ramp.toString(), "--bits", "16", "--height", height.toString(), "--normal", normal.toString());
        assertThat(r.code()).as(r.toString()).isZero();
        assertThat(r.out()).contains("(16-bit, +Y up");

        Raster h = ImageIO.read(height.toFile()).getRaster();
        assertThat(h.getSampleModel().getSampleSize(0)).isEqualTo(16);
        assertThat(levels(h, 0)).as("distinct height levels along a row").isGreaterThan(4000);

        BufferedImage n = ImageIO.read(normal.toFile());
        assertThat(n.getColorModel().getComponentSize()).containsExactly(16, 16, 16);
        // four-cross normal of z = 8 h with dh/dx = TOP / (W - 1): x = -8 TOP / (W - 1) before normalising
        double slope = 8 * TOP / (W - 1);
        int expected = (int) Math.round((-slope / Math.sqrt(1 + slope * slope) + 1) * 32767.5);
        Raster nr = n.getRaster();
        for (int x = 1; x < W - 1; x++)
            assertThat(Math.abs(nr.getSample(x, 1, 0) - expected)).as("red at x = %d", x).isLessThanOrEqualTo(1);
        NormalMap read = NormalMapFiles.read(normal, W, H, YAxis.UP);
        assertThat(read.data()[3 * (W + 100)]).isCloseTo((float) (-slope), org.assertj.core.data.Offset.offset(1e-4f));
    }

    @Test void the_same_ramp_in_8_bits_is_terraced() throws IOException {
        Path ramp = ramp(8);
        Path height = dir.resolve("h8.png");
        assertThat(Cli.run("build", ramp.toString(), "--bits", "16", "--height", height.toString(), "--normal", dir.resolve("n8.png").toString()).code()).isZero();
        assertThat(levels(ImageIO.read(height.toFile()).getRaster(), 0)).isLessThanOrEqualTo(27);
    }

    @Test void sixteen_bit_normal_maps_round_trip_within_one_step() throws IOException {
        float[] xyz = new float[3 * 64 * 8];
        java.util.Random rnd = new java.util.Random(12);
        for (int i = 0; i < 64 * 8; i++) {
            double x = rnd.nextGaussian() * 0.3, y = rnd.nextGaussian() * 0.3, z = 1, len = Math.sqrt(x * x + y * y + z * z);
            xyz[3 * i] = (float) (x / len);
            xyz[3 * i + 1] = (float) (y / len);
            xyz[3 * i + 2] = (float) (z / len);
        }
        NormalMap map = new NormalMap(64, 8, xyz);
        for (YAxis y : YAxis.values()) {
            Path f = dir.resolve("n16_" + y + ".png");
            NormalMapFiles.write(map, f, y, 16);
            float[] back = NormalMapFiles.read(f, 64, 8, YAxis.UP).data();
            for (int i = 0; i < xyz.length; i++) assertThat(Math.abs(back[i] - xyz[i])).as("component %d, %s", i, y).isLessThan(1e-4f);
        }
    }

    /** A W x H gray PNG of {@code bits} bits whose value rises from 0 to TOP left to right. */
    private Path ramp(int bits) throws IOException {
        int max = (1 << bits) - 1;
        ComponentColorModel cm = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_GRAY), new int[] {bits}, false, false,
                Transparency.OPAQUE, bits == 16 ? DataBuffer.TYPE_USHORT : DataBuffer.TYPE_BYTE);
        WritableRaster raster = cm.createCompatibleWritableRaster(W, H);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) raster.setSample(x, y, 0, (int) Math.round(TOP * x / (W - 1) * max));
        Path file = dir.resolve("ramp" + bits + ".png");
        ImageIO.write(new BufferedImage(cm, raster, false, null), "png", file.toFile());
        return file;
    }

    private static int levels(Raster r, int row) {
        Set<Integer> seen = new TreeSet<>();
        for (int x = 0; x < r.getWidth(); x++) seen.add(r.getSample(x, row, 0));
        return seen.size();
    }
}
