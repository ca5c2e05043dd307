package org.treps.io.mesh;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.awt.image.Raster;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.treps.cli.Cli;

/**
 * A capture goes everywhere a painting goes: capture the Cycles photos, mesh the folder and check the solid with the
 * exports tests' checker; render it at one of the capture's own lights and compare with that photo (docs/capture.md
 * records the PSNR).
 */
class CaptureRoundTripTest {
    static final Path SET = Path.of("src/test/resources/capture/diffuse");
    static final double PIXEL_MM = 0.25;
    static final double CX = 207.4, CY = 48.6, R = 38.4;   // the sphere, from truth.txt
    @TempDir static Path dir;
    static Path capture;

    @BeforeAll static void capture() {
        capture = dir.resolve("cap");
        Cli r = Cli.run("capture", SET.resolve("lights.lp").toString(), "--out-dir", capture.toString(), "--pixel-mm", String.valueOf(PIXEL_MM),
                "--sphere", CX + "," + CY + "," + R);
        assertThat(r.code()).as(r.toString()).isZero();
    }

    @Test void mesh_of_a_capture_is_a_closed_solid_of_the_measured_size() throws Exception {
        for (String format : List.of("stl", "glb")) {
            Path out = dir.resolve("cap." + format);
            Cli r = Cli.run("mesh", capture.toString(), "--out", out.toString());
            assertThat(r.code()).as(r.toString()).isZero();
            TriangleSoup s = MeshExportTest.read(out);
            assertThat(MeshChecks.closedProblem(s)).as(format).isNull();
            double[] b = MeshChecks.bounds(s);
            assertThat(b[3]).as("width: 256 pixels of 0.25 mm").isCloseTo(64, offset(1e-3));
            assertThat(b[4]).isCloseTo(64, offset(1e-3));
            String depth = r.out().replaceAll("(?s).*x ([0-9.]+) mm, closed solid.*", "$1");
            assertThat(b[5]).as("top at base + measured depth").isCloseTo(Double.parseDouble(depth), offset(0.01));
        }
    }

    @Test void render_at_a_capture_light_resembles_its_photo() throws Exception {
        List<String> lp = Files.readAllLines(SET.resolve("lights.lp"));
        String[] f = lp.get(13).trim().split("\\s+");   // 12.png, 45 degrees up
        // a capture folder renders in linear light unless told otherwise: the photo is sRGB of albedo times n.l
        assertThat(renderPsnr(f, "auto")).as("PSNR of render against photo, dB (docs/capture.md: 53.6)").isGreaterThan(45);
        assertThat(renderPsnr(f, "off")).as("lit as stored, the sRGB colour times n.l (docs/capture.md: 20.0)").isLessThan(25);
    }

    private static double renderPsnr(String[] lpLine, String linearLight) throws Exception {
        Path out = dir.resolve("lit-" + linearLight + ".png");
        List<String> args = new java.util.ArrayList<>(List.of("render", capture.toString(), "--out", out.toString(),
                "--light-dir", lpLine[1] + "," + lpLine[2] + "," + lpLine[3], "--ambient", "0", "--diffuse", "1", "--specular", "0"));
        if (!linearLight.equals("auto")) args.addAll(List.of("--linear-light", linearLight));
        Cli r = Cli.run(args.toArray(String[]::new));
        assertThat(r.code()).as(r.toString()).isZero();
        return psnr(out, SET.resolve(lpLine[0]));
    }

    /** PSNR (8-bit RGB) over the pixels off the sphere. */
    static double psnr(Path a, Path b) throws Exception {
        Raster x = ImageIO.read(a.toFile()).getRaster(), y = ImageIO.read(b.toFile()).getRaster();
        double ss = 0;
        long n = 0;
        int[] p = new int[4], q = new int[4];
        for (int j = 0; j < x.getHeight(); j++)
            for (int i = 0; i < x.getWidth(); i++) {
                if (Math.hypot(i + 0.5 - CX, j + 0.5 - CY) <= R * 1.1) continue;
                x.getPixel(i, j, p);
                y.getPixel(i, j, q);
                for (int c = 0; c < 3; c++) { double d = p[c] - q[c]; ss += d * d; }
                n += 3;
            }
        return 10 * Math.log10(255.0 * 255.0 / (ss / n));
    }

    static String fmt(double v) { return String.format(Locale.ROOT, "%.2f", v); }
}
